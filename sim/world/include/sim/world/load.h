// Loading worlds and deriving their static collision geometry.
//
// LoadWorld reads a world directory written by `splintr-sim build-world`
// (world.gltf + world.bin + PNG textures + ground_truth.yaml), or any single mesh file:
// .gltf/.glb through tinygltf, every other format (OBJ, DAE, FBX, ...) through assimp,
// with an optional sidecar `<mesh>.yaml` (same schema as ground_truth.yaml) giving the
// ground truth of a foreign mesh. glTF is +y up; the loader converts to REP-103 W (+z up).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "common/options.h"
#include "sim/world/world.h"

namespace sim {

// What a loaded world may hold: a world directory is untrusted input, and these bound the
// memory and time a hostile file can cost. Exceeding one is an InputError naming the file.
struct WorldLoadLimits {
  int max_node_depth = 64;        // glTF node nesting, [1, 100000]; our writer nests 2 (root,
                                  // mesh); exporters' hierarchies (Blender rigs) stay in the tens
  int max_vertices = 4000000;     // vertices over all meshes, [1, 100000000]; the shipped
                                  // boyd_floor1 has ~60 k, and 4 M at 32 B each is 128 MB
  int max_texture_pixels = 16777216;  // pixels of one texture image, [1, 1 << 28]: 4096 x 4096
                                      // (48 MB as BGR); shipped textures are at most 512 x 512
  void Visit(common::OptionsVisitor& v);
  std::string Validate() const;
};

// Loads a world. `name_or_path` is either a bare name, resolved to
// `<SPLINTR_SOURCE_DIR>/assets/hallways/<name>/`, a world directory, or a mesh file.
// Throws common::InputError naming the file, field and value on any bad input. Every file
// a world names (glTF buffers and images, OBJ materials and textures) must resolve inside
// the world's directory: a URI that is absolute, climbs out with "..", or is a symlink
// pointing outside is refused before it is opened.
World LoadWorld(const std::string& name_or_path, const WorldLoadLimits& limits = {});

// Opening angle (radians, >= 0) of a door leaf in a given state: closed 0, ajar ≈ 20°,
// open ≈ 90°.
float DoorOpenAngle(DoorState state);

// Pose in W of a door leaf mesh whose door is in `state` (the leaf is modelled closed;
// this rotates it about the hinge's vertical axis by open_sign * DoorOpenAngle(state)).
glm::mat4 DoorLeafPose(const World& world, const Mesh& leaf, DoorState state);

// Every colliding triangle of the world, in W, for Bullet static collision.
struct CollisionTriangles {
  std::vector<glm::vec3> vertices_W;  // metres, frame W
  std::vector<uint32_t> indices;      // 3 per triangle, into vertices_W
};

// Collects every mesh with `collides` set, in W, with door leaves posed by `doors`
// (one state per World::doors entry; empty = each door as built, Door::state).
// Throws std::invalid_argument if `doors` is non-empty and its size differs.
CollisionTriangles StaticCollision(const World& world, const std::vector<DoorState>& doors);

}  // namespace sim
