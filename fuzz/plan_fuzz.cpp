// libFuzzer: the floor-plan YAML loader and the world builder (sim/world/src/plan.cpp) on
// arbitrary text. Limits tighter than the defaults keep each run short (a valid plan of
// 5 km of corridor is slow by design, not a finding); they are the builder's own options.
#include <cstdint>
#include <string>

#include "fuzz_support.h"
#include "sim/world/build.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  fuzz::CleanRejectionsOnly([&] {
    const sim::PlanLimits limits{.max_extent_m = 100, .max_corridor_length_m = 200, .max_points = 64};
    const sim::Plan plan = sim::ParsePlan(text, "fuzz_plan.yaml", limits);
    (void)sim::BuildWorld(plan);
  });
  return 0;
}
