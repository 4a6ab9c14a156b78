// sim::World — the immutable model of a simulated building: meshes, materials,
// lights, labelled props and the ground-truth place graph. Frames follow ROS REP-103:
// metres, radians, x forward, y left, z up; world frame W has z = 0 on the floor.
//
// This header is the contract between sim/world (which builds and loads worlds),
// sim/render (which draws them) and sim/robot_create (which collides with them).
// Nothing here depends on splintr/.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>
#include <opencv2/core.hpp>

namespace sim {

// A surface material. The texture, when present, is 8-bit BGR (OpenCV order) and is
// sampled with the mesh's uvs; otherwise `color` (linear RGB in [0,1]) is used.
struct Material {
  std::string name;
  cv::Mat texture_bgr;           // CV_8UC3, may be empty
  std::string texture_path;      // file the texture came from (relative to the world dir)
  glm::vec3 color{0.8f, 0.8f, 0.8f};
  float emissive = 0.0f;         // 0 = lit normally, 1 = self-lit (exit signs, lights)
};

// A triangle mesh. Vertices are in the mesh frame M; X_WM places it in W.
// Doors are hinged meshes: their pose depends on a door state (see Door).
struct Mesh {
  std::string name;
  std::vector<glm::vec3> positions;  // p_M, metres
  std::vector<glm::vec3> normals;    // unit, frame M
  std::vector<glm::vec2> uvs;        // texture coordinates
  std::vector<uint32_t> indices;     // 3 per triangle
  int material = -1;                 // index into World::materials
  glm::mat4 X_WM{1.0f};              // pose of the mesh frame in W
  int label = 0;                     // id of the labelled prop this mesh belongs to (0 = none)
  int door = -1;                     // index into World::doors when this is a door leaf
  bool collides = true;              // takes part in Bullet static collision
  bool visible = true;               // drawn by the renderer; false for collision-only proxies
                                     // (a furniture model's convex hull)
};

// A door leaf hinged about a vertical axis through `hinge_W`. The leaf mesh is
// modelled closed; opening angle rotates it about +z by `open_angle` (radians).
enum class DoorState { kClosed, kAjar, kOpen };
// The names of the door states, by value ({"closed", "ajar", "open"}): every file that holds a
// door state (plans, ground truth, scenario events) reads and writes these, e.g. through
// common::VisitEnum(v, "state", &state, DoorStateNames(), ...).
const std::vector<const char*>& DoorStateNames();
const char* ToString(DoorState state);
// The state called `name`, or nullopt.
std::optional<DoorState> DoorStateFromName(const std::string& name);
struct Door {
  std::string id;
  glm::vec3 hinge_W{0.0f};
  float open_sign = 1.0f;            // +1 opens counter-clockwise seen from above
  DoorState state = DoorState::kClosed;
  std::string room_number;
};

// A ceiling point light.
struct Light {
  glm::vec3 p_W{0.0f};
  glm::vec3 color{1.0f, 1.0f, 1.0f};
  float intensity = 1.0f;
};

// A labelled prop (door plate, name plate, poster, logo, exit sign, emergency light,
// fire extinguisher, water fountain, bulletin board, elevator door, furniture model).
struct Prop {
  int label = 0;                     // > 0, unique, the value in the label image
  std::string name;                  // e.g. "room plate 515", "IAI logo"
  std::string kind;                  // e.g. "room_plate", "poster", "exit_sign"
  glm::vec3 p_W{0.0f};               // centre of the prop
  float yaw = 0.0f;                  // facing direction (outward normal) in W
  glm::vec2 size{0.0f};              // width, height in metres
  std::string text;                  // text drawn on it, if any
  float depth = 0.0f;                // front to back, metres; 0 = flat or not recorded
  std::string model;                 // furniture models: the catalog id ("Blend Swap CC-0#dustbin")
};

// A third-party work copied into a built world (a furniture model, a photograph, a font's
// glyphs, a text corpus), listed in the world's ATTRIBUTION file with its licence.
struct Attribution {
  std::string kind;                  // "model", "photo", "font" or "text"
  std::string title;                 // e.g. "Chair (Blend Swap CC-0#plasticChair)"
  std::string author;                // as the source names them
  std::string licence;               // as the source states it
  std::string source;                // where it was copied from (Debian package, file)
  std::vector<std::string> used_by;  // names of the props that show it
};

// A ground-truth place: one every ~1 m along the corridors.
struct Place {
  int id = 0;
  double x = 0.0, y = 0.0, yaw = 0.0;  // pose in W; yaw along the corridor
  std::string corridor;
};

// The ground truth of a world. SPLINTR never sees it; the scorer does.
struct GroundTruth {
  std::vector<Place> places;
  std::vector<std::pair<int, int>> edges;   // undirected adjacency, place ids
  std::vector<Prop> props;
  // Id of the place nearest to (x, y) in W.
  int NearestPlace(double x, double y) const;
};

struct World {
  std::string name;
  std::string directory;             // where it was loaded from
  std::vector<Material> materials;
  std::vector<Mesh> meshes;
  std::vector<Door> doors;
  std::vector<Light> lights;
  float ambient = 0.35f;             // ambient light level, [0, 1]
  GroundTruth truth;
  std::vector<Attribution> attributions;  // third-party works in it (empty for plans that use none)
};

}  // namespace sim
