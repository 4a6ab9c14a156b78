// `splintr-sim build-world PLAN.yaml -o DIR`: floor plan -> glTF 2.0 + textures + ground truth.
#include <cstdio>
#include <memory>

#include "commands.h"
#include "common/lock.h"
#include "sim/world/build.h"

void AddBuildWorldCommand(CLI::App& app) {
  struct Args { std::string plan, out; };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("build-world", "Build a hallway world (glTF 2.0 + PNG textures + ground_truth.yaml) from a floor-plan YAML");
  cmd->add_option("plan", args->plan, "floor-plan YAML (see assets/hallways/*/plan.yaml)")->required();
  cmd->add_option("-o,--out", args->out, "output directory, e.g. assets/hallways/NAME/")->required();
  cmd->callback([args] {
    common::CheckOutputDir(args->out, "--out");
    const sim::World world = sim::BuildWorldFromPlan(args->plan);
    const common::OutputDirLock lock(args->out, "--out");  // one build-world into DIR at a time
    sim::WriteWorld(world, args->out);
    std::printf("built %s: %zu meshes, %zu triangles, %zu materials, %zu doors, %zu props, %zu places, %zu edges -> %s\n",
                world.name.c_str(), world.meshes.size(), sim::TriangleCount(world), world.materials.size(),
                world.doors.size(), world.truth.props.size(), world.truth.places.size(), world.truth.edges.size(),
                args->out.c_str());
  });
}
