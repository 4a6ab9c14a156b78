// `splintr-sim generate-world --seed N [--style S] [--size S] ... -o DIR`: a generated building
// (sim/world/generate.h): DIR/plan.yaml, then the world built from it into DIR, as build-world.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "commands.h"
#include "common/errors.h"
#include "common/file.h"
#include "common/lock.h"
#include "common/options.h"
#include "sim/world/build.h"
#include "sim/robot_create/route_generate.h"
#include "sim/world/generate.h"
#include "sim/world/load.h"

namespace {

template <typename E>
E FromName(const std::string& option, const std::string& value, const std::vector<const char*>& names) {
  for (size_t i = 0; i < names.size(); ++i)
    if (value == names[i]) return static_cast<E>(i);
  std::string list;
  for (const char* n : names) list += (list.empty() ? "" : ", ") + std::string(n);
  throw common::InputError("<argument>", option, value, "must be one of " + list);
}

}  // namespace

void AddGenerateWorldCommand(CLI::App& app) {
  struct Args {
    sim::GenerateOptions o;
    std::string style = "office", size = "small", out;
    bool plan_only = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("generate-world", "Generate a building (floor plan YAML) from a seed and a style, and build it");
  cmd->add_option("--seed", args->o.seed, "every draw, [0, 2147483647]")->required();
  cmd->add_option("--style", args->style, "office, school, lab or hospital (corridor widths, door spacing, numbering, finishes)");
  cmd->add_option("--size", args->size, "small (2 x 1 room blocks), medium (2 x 2 or 3 x 1), large (3 x 2)");
  cmd->add_option("--repetitiveness", args->o.repetitiveness, "share of repetitive corridors, [0, 1] (default 0.5)");
  cmd->add_option("--spurs", args->o.spurs, "dead-end spurs out of the ring, [0, 4]; -1 = 1-2 from the seed");
  cmd->add_option("--lobby", args->o.lobby, "an elevator lobby: 1 yes, 0 no, -1 = the style's share");
  cmd->add_option("--name", args->o.name, "world name (default gen_<style>_<seed>)");
  cmd->add_flag("--plan-only", args->plan_only, "write DIR/plan.yaml only, do not build");
  cmd->add_option("-o,--out", args->out, "output directory: plan.yaml and the built world")->required();
  cmd->callback([args] {
    args->o.style = FromName<sim::GenerateOptions::Style>("--style", args->style, sim::GenerateOptions::StyleNames());
    args->o.size = FromName<sim::GenerateOptions::Size>("--size", args->size, sim::GenerateOptions::SizeNames());
    const std::string yaml = sim::GeneratePlanYaml(args->o);  // validates the options first
    common::CheckOutputDir(args->out, "--out");
    const common::OutputDirLock lock(args->out, "--out");
    const std::string plan = (std::filesystem::path(args->out) / "plan.yaml").string();
    common::WriteFileAtomic(plan, yaml);
    if (args->plan_only) {
      std::printf("generated %s\n", plan.c_str());
      return;
    }
    const sim::World world = sim::BuildWorldFromPlan(plan);
    sim::WriteWorld(world, args->out);
    std::printf("generated %s: %zu meshes, %zu triangles, %zu doors, %zu props, %zu places, %zu edges -> %s\n",
                world.name.c_str(), world.meshes.size(), sim::TriangleCount(world), world.doors.size(),
                world.truth.props.size(), world.truth.places.size(), world.truth.edges.size(), args->out.c_str());
  });
}

// `splintr-sim generate-route --world W --seed N [--revisit-share R] [--kidnaps K] -o FILE`.
void AddGenerateRouteCommand(CLI::App& app) {
  struct Args {
    sim::RouteGenerateOptions o;
    std::string world, out;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("generate-route", "Generate a route: a tour of a world's corridors with revisits and optional kidnaps");
  cmd->add_option("--world", args->world, "world name (assets/hallways/NAME) or directory")->required();
  cmd->add_option("--seed", args->o.seed, "start place, revisit targets, kidnaps, [0, 2147483647]");
  cmd->add_option("--revisit-share", args->o.revisit_share, "places visited twice or more, at least this share, [0, 1] (default 0.3)");
  cmd->add_option("--kidnaps", args->o.kidnaps, "teleports onto visited places in the second half, [0, 50] (default 0)");
  cmd->add_option("--step", args->o.step_m, "capture stops every STEP metres, [0.05, 20] (default 1)");
  cmd->add_option("-o,--out", args->out, "route YAML to write")->required();
  cmd->callback([args] {
    common::ThrowIfInvalid(args->o.Validate(), "generate-route", "");  // before loading the world
    const sim::World world = sim::LoadWorld(args->world);
    const sim::Route route = sim::GenerateRoute(world, args->o);
    common::WriteFileAtomic(args->out, sim::RouteYaml(route));
    const sim::RouteCoverage c = sim::CoverageOf(world, route);
    std::printf("generated %s: %zu items, places passed %.2f, revisited %.2f (planned stops)\n", args->out.c_str(),
                route.items.size(), c.visited, c.revisited);
  });
}
