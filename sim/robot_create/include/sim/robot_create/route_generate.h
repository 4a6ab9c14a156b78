// Generated routes (issue 16): a tour of a world's place graph that drives every corridor,
// then revisits places until a chosen share of them is seen twice (the tour's own backtracking
// out of dead ends already revisits in the opposite direction), with optional kidnaps onto
// ground the tour has already mapped. Waypoints are places (on the corridors' centre lines);
// straight runs are merged into one leg. The same world and options give the same route.
#pragma once

#include <string>

#include "common/options.h"
#include "sim/robot_create/route.h"
#include "sim/world/world.h"

namespace sim {

struct RouteGenerateOptions {
  int seed = 1;                 // the start place, revisit targets, kidnaps, [0, 2147483647]
  double revisit_share = 0.3;   // at least this share of the places visited twice or more, [0, 1]
  int kidnaps = 0;              // teleports onto already-visited places, in the second half, at
                                // distinct stops (fewer only when the tour's second half has
                                // fewer stops), [0, 50]
  double step_m = 1.0;          // capture stops every step_m (thesis §5.2.6: about 1 m), [0.05, 20]
  void Visit(common::OptionsVisitor& v);
  std::string Validate() const;
};

// Throws common::InputError when the world has no places or the options are out of range.
Route GenerateRoute(const World& world, const RouteGenerateOptions& options);

// The shares of the world's places the route's planned stops (every step_m along its legs,
// counted on across waypoints) come within 0.5 m of at least once and more than once. The
// robot's own stops (RunRoute) fall near these, not on them exactly.
struct RouteCoverage {
  double visited = 0, revisited = 0;
};
RouteCoverage CoverageOf(const World& world, const Route& route);

}  // namespace sim
