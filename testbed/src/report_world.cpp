// The report's sim side (splintr_testbed): a world's floor plan, and gathering a simulated
// run's report with it. The rest of the report is sim-free (report.cpp, splintr_scoring).
#include <array>
#include <cmath>
#include <filesystem>
#include <set>
#include <string>
#include <utility>

#include "sim/world/world.h"
#include "testbed/report.h"

namespace testbed {

// ---- The floor plan ---------------------------------------------------------------------

FloorPlan FloorPlanOf(const sim::World& world) {
  FloorPlan plan;
  plan.world = world.name;
  auto cm = [](float v) { return std::lround(v * 100.0); };
  std::set<std::array<long, 4>> seen_walls, seen_doors;
  for (const sim::Mesh& mesh : world.meshes) {
    if (mesh.label != 0) continue;
    const bool door = mesh.door >= 0;
    if (!door && !mesh.collides) continue;
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
      // The triangle in W.
      glm::vec3 p[3];
      bool ok = true;
      for (int k = 0; k < 3; ++k) {
        const uint32_t i = mesh.indices[t + k];
        ok = ok && i < mesh.positions.size();
        if (ok) p[k] = glm::vec3(mesh.X_WM * glm::vec4(mesh.positions[i], 1.0f));
      }
      if (!ok) continue;
      const glm::vec3 n = glm::cross(p[1] - p[0], p[2] - p[0]);
      const float len = glm::length(n);
      if (len < 1e-9f) continue;
      const float nz = n.z / len;
      if (std::abs(nz) < 0.2f) {
        // A vertical face: its footprint is the longest of the three projected sides.
        int a = 0, b = 1;
        float best = -1;
        for (int i = 0; i < 3; ++i) {
          for (int j = i + 1; j < 3; ++j) {
            const float d = glm::length(glm::vec2(p[i]) - glm::vec2(p[j]));
            if (d > best) {
              best = d;
              a = i;
              b = j;
            }
          }
        }
        if (best < 0.02f) continue;
        std::array<long, 4> key{cm(p[a].x), cm(p[a].y), cm(p[b].x), cm(p[b].y)};
        if (std::make_pair(key[0], key[1]) > std::make_pair(key[2], key[3])) {
          std::swap(key[0], key[2]);
          std::swap(key[1], key[3]);
        }
        if (!(door ? seen_doors : seen_walls).insert(key).second) continue;
        (door ? plan.doors : plan.walls).push_back({key[0] / 100.0, key[1] / 100.0, key[2] / 100.0, key[3] / 100.0});
      } else if (!door && std::abs(nz) > 0.9f &&
                 std::max({std::abs(p[0].z), std::abs(p[1].z), std::abs(p[2].z)}) < 0.05f) {
        // An upward face at floor height.
        plan.floor.push_back({cm(p[0].x) / 100.0, cm(p[0].y) / 100.0, cm(p[1].x) / 100.0, cm(p[1].y) / 100.0,
                              cm(p[2].x) / 100.0, cm(p[2].y) / 100.0});
      }
    }
  }
  for (const sim::Place& p : world.truth.places) plan.places.push_back({p.id, p.x, p.y, p.corridor});
  plan.place_edges = world.truth.edges;
  for (const sim::Prop& p : world.truth.props) plan.props.push_back({p.name, p.kind, p.text, p.p_W.x, p.p_W.y});
  return plan;
}

ReportData GatherReport(const std::string& run_dir, const sim::World& world) {
  return GatherReport(run_dir, FloorPlanOf(world));
}

void WriteReport(const std::string& run_dir, const sim::World& world) {
  RenderReport(GatherReport(run_dir, world), (std::filesystem::path(run_dir) / "report.html").string());
}

}  // namespace testbed
