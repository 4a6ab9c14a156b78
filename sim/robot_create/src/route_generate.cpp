#include "sim/robot_create/route_generate.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <set>

#include "common/errors.h"
#include "common/rng.h"

namespace sim {

void RouteGenerateOptions::Visit(common::OptionsVisitor& v) {
  v.Field("seed", &seed, "start place, revisit targets, kidnaps, [0, 2147483647]");
  v.Field("revisit_share", &revisit_share, "places visited twice or more, at least this share, [0, 1]");
  v.Field("kidnaps", &kidnaps, "teleports onto already-visited places in the second half, [0, 50]");
  v.Field("step_m", &step_m, "capture stops every step_m, m, [0.05, 20]");
}

std::string RouteGenerateOptions::Validate() const {
  return common::FirstError({common::CheckRange("seed", seed, 0, 2147483647),
                             common::CheckRange("revisit_share", revisit_share, 0, 1),
                             common::CheckRange("kidnaps", kidnaps, 0, 50), common::CheckRange("step_m", step_m, 0.05, 20)});
}

namespace {

struct PlaceGraph {
  std::vector<Place> places;             // index = position here
  std::vector<std::vector<int>> next;    // neighbours, sorted by index (deterministic)
};

PlaceGraph GraphOf(const World& world) {
  PlaceGraph g;
  g.places = world.truth.places;
  std::map<int, int> index;
  for (size_t i = 0; i < g.places.size(); ++i) index[g.places[i].id] = static_cast<int>(i);
  g.next.resize(g.places.size());
  for (const auto& [a, b] : world.truth.edges) {
    if (!index.count(a) || !index.count(b)) continue;
    g.next[index[a]].push_back(index[b]);
    g.next[index[b]].push_back(index[a]);
  }
  for (auto& n : g.next) {
    std::sort(n.begin(), n.end());
    n.erase(std::unique(n.begin(), n.end()), n.end());
  }
  return g;
}

// Shortest path (fewest edges, ties by index order) from `from` to the nearest place that
// `want` accepts; empty when none is reachable. Includes `from`.
template <typename Want>
std::vector<int> PathTo(const PlaceGraph& g, int from, Want want) {
  std::vector<int> prev(g.places.size(), -2);
  std::deque<int> q{from};
  prev[from] = -1;
  while (!q.empty()) {
    const int u = q.front();
    q.pop_front();
    if (u != from && want(u)) {
      std::vector<int> path;
      for (int v = u; v != -1; v = prev[v]) path.push_back(v);
      std::reverse(path.begin(), path.end());
      return path;
    }
    for (int v : g.next[u])
      if (prev[v] == -2) prev[v] = u, q.push_back(v);
  }
  return {};
}

}  // namespace

Route GenerateRoute(const World& world, const RouteGenerateOptions& o) {
  common::ThrowIfInvalid(o.Validate(), "generate-route", "");
  const PlaceGraph g = GraphOf(world);
  if (g.places.empty()) throw common::InputError(world.name, "places", "0", "the world has no places to drive");
  common::SplitMix64 r(common::Mix(0x726f757465ull ^ static_cast<uint64_t>(o.seed)));
  const int n = static_cast<int>(g.places.size());
  // The tour: from a seeded start, always on to the nearest unvisited place (its path runs
  // back through visited ones out of dead ends: revisits, the other way).
  std::vector<int> tour{static_cast<int>(r.Below(static_cast<uint64_t>(n)))};
  std::vector<int> visits(n, 0);
  visits[tour[0]] = 1;
  auto walk = [&](const std::vector<int>& path) {
    for (size_t k = 1; k < path.size(); ++k) {
      tour.push_back(path[k]);
      ++visits[path[k]];
    }
  };
  for (;;) {
    const std::vector<int> path = PathTo(g, tour.back(), [&](int v) { return visits[v] == 0; });
    if (path.empty()) break;
    walk(path);
  }
  // Revisits: on to seeded places seen once until the share is met.
  auto revisited = [&] { return static_cast<double>(std::count_if(visits.begin(), visits.end(), [](int v) { return v > 1; })) / n; };
  for (int guard = 0; revisited() < o.revisit_share && guard < 4 * n; ++guard) {
    const int target = static_cast<int>(r.Below(static_cast<uint64_t>(n)));
    if (visits[target] > 1 || target == tour.back()) continue;
    const std::vector<int> path = PathTo(g, tour.back(), [&](int v) { return v == target; });
    if (!path.empty()) walk(path);
  }
  // Kidnaps: at seeded points of the second half, onto a place visited before that point,
  // facing along its corridor (either way); the tour goes on from there to where it was.
  // Distinct points (a repeated draw is drawn again, so `kidnaps` is what the route holds
  // while the second half has room; a set of draws once gave two of three).
  std::set<size_t> kidnap_at;
  const size_t room = tour.size() > 4 ? tour.size() / 2 : 0;  // the second half's points
  for (int k = 0; k < o.kidnaps && kidnap_at.size() < room; ++k) {
    for (int tries = 0; tries < 1000; ++tries) {
      if (kidnap_at.insert(tour.size() / 2 + static_cast<size_t>(r.Below(tour.size() / 2))).second) break;
    }
  }
  Route route;
  route.step_m = o.step_m;
  const Place& s0 = g.places[tour[0]];
  double start_yaw = s0.yaw;
  if (tour.size() > 1) start_yaw = std::atan2(g.places[tour[1]].y - s0.y, g.places[tour[1]].x - s0.x);
  route.start = {s0.x, s0.y, start_yaw};
  std::vector<int> kidnapped_tour;
  std::vector<bool> is_kidnap;
  for (size_t k = 0; k < tour.size(); ++k) {
    if (kidnap_at.count(k) && k > 0) {
      // A place of the tour before now, other than this one (drawn again while it is).
      int onto = tour[r.Below(k)];
      for (int tries = 0; onto == tour[k] && tries < 1000; ++tries) onto = tour[r.Below(k)];
      if (onto != tour[k]) {
        kidnapped_tour.push_back(onto);
        is_kidnap.push_back(true);
        // Back to where the tour was, then on.
        const std::vector<int> back = PathTo(g, onto, [&](int v) { return v == tour[k]; });
        for (size_t j = 1; j + 1 < back.size(); ++j) {
          kidnapped_tour.push_back(back[j]);
          is_kidnap.push_back(false);
        }
      }
    }
    if (k > 0) {
      kidnapped_tour.push_back(tour[k]);
      is_kidnap.push_back(false);
    }
  }
  // Waypoints: the turning places only (collinear runs merged), kidnaps as they are.
  glm::dvec2 prev(s0.x, s0.y);
  for (size_t k = 0; k < kidnapped_tour.size(); ++k) {
    const Place& p = g.places[kidnapped_tour[k]];
    RouteItem item;
    if (is_kidnap[k]) {
      item.kind = RouteItem::Kind::kKidnap;
      const bool flip = r.Below(2) == 1;
      item.pose = {p.x, p.y, flip ? std::remainder(p.yaw + M_PI, 2 * M_PI) : p.yaw};
      route.items.push_back(item);
      prev = {p.x, p.y};
      continue;
    }
    const bool last = k + 1 == kidnapped_tour.size() || is_kidnap[k + 1];
    if (!last) {
      const Place& q = g.places[kidnapped_tour[k + 1]];
      const glm::dvec2 a = glm::dvec2(p.x, p.y) - prev, b = glm::dvec2(q.x - p.x, q.y - p.y);
      const double cross = a.x * b.y - a.y * b.x, dot = a.x * b.x + a.y * b.y;
      if (std::fabs(cross) < 1e-6 * std::max(1.0, glm::length(a) * glm::length(b)) && dot > 0) continue;  // straight on
    }
    item.kind = RouteItem::Kind::kWaypoint;
    item.pose = {p.x, p.y, 0.0};
    route.items.push_back(item);
    prev = {p.x, p.y};
  }
  if (route.items.empty()) {  // a one-place world: stay
    RouteItem item;
    item.pose = {s0.x, s0.y, 0.0};
    route.items.push_back(item);
  }
  return route;
}

RouteCoverage CoverageOf(const World& world, const Route& route) {
  std::map<int, int> seen;
  glm::dvec2 at(route.start.x, route.start.y);
  auto stop = [&](glm::dvec2 p) {
    const int id = world.truth.NearestPlace(p.x, p.y);
    for (const Place& q : world.truth.places)
      if (q.id == id && std::hypot(q.x - p.x, q.y - p.y) < 0.5) ++seen[id];
  };
  stop(at);
  double carry = 0;  // distance since the last stop
  for (const RouteItem& item : route.items) {
    const glm::dvec2 to(item.pose.x, item.pose.y);
    if (item.kind == RouteItem::Kind::kKidnap) {
      at = to;
      carry = 0;
      stop(at);
      continue;
    }
    const double len = glm::length(to - at);
    double s = route.step_m - carry;
    for (; s <= len + 1e-9; s += route.step_m) stop(at + (to - at) * (s / std::max(len, 1e-12)));
    carry = len - (s - route.step_m);
    at = to;
  }
  RouteCoverage c;
  const double n = static_cast<double>(std::max<size_t>(1, world.truth.places.size()));
  c.visited = static_cast<double>(seen.size()) / n;
  c.revisited = static_cast<double>(std::count_if(seen.begin(), seen.end(), [](const auto& kv) { return kv.second > 1; })) / n;
  return c;
}

}  // namespace sim
