// Small in-test worlds as sim::CollisionTriangles: a tiled floor and axis-aligned boxes.
#pragma once

#include <glm/glm.hpp>

#include "sim/world/load.h"

namespace sim::test {

// Adds the 12 triangles of the box [lo, hi] (metres, W).
inline void AddBox(CollisionTriangles* t, glm::vec3 lo, glm::vec3 hi) {
  const uint32_t b = static_cast<uint32_t>(t->vertices_W.size());
  for (int i = 0; i < 8; ++i)
    t->vertices_W.push_back({(i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z});
  const uint32_t faces[6][4] = {{0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1},
                                {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3}};
  for (const auto& f : faces)
    for (uint32_t k : {f[0], f[1], f[2], f[0], f[2], f[3]}) t->indices.push_back(b + k);
}

// A floor of `tile`-metre square tiles (two triangles each) covering [-half, half]² at z = 0,
// like a real world mesh with many internal edges.
inline CollisionTriangles Floor(float half = 6.0f, float tile = 1.0f) {
  CollisionTriangles t;
  const int n = static_cast<int>(2.0f * half / tile + 0.5f);
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j)
      t.vertices_W.push_back({-half + i * tile, -half + j * tile, 0.0f});
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const uint32_t a = i * (n + 1) + j, b = a + n + 1;
      for (uint32_t k : {a, b, b + 1, a, b + 1, a + 1}) t.indices.push_back(k);
    }
  return t;
}

// Floor plus a 0.1 m thick, 2.5 m high wall whose near face is the plane x = face_x.
inline CollisionTriangles FloorAndWall(float face_x) {
  CollisionTriangles t = Floor();
  AddBox(&t, {face_x, -5.0f, 0.0f}, {face_x + 0.1f, 5.0f, 2.5f});
  return t;
}

}  // namespace sim::test
