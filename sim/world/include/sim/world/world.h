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
  // How a material's fragments combine with what is already drawn.
  enum class Blend {
    kOpaque,    // replaces (the default)
    kMultiply,  // multiplies the colour below (decals: stains, scuffs, glass); drawn after
                // every opaque mesh, writes neither depth nor labels nor surface classes
  };
  std::string name;
  cv::Mat texture_bgr;           // CV_8UC3, may be empty
  std::string texture_path;      // file the texture came from (relative to the world dir)
  glm::vec3 color{0.8f, 0.8f, 0.8f};
  float emissive = 0.0f;         // 0 = lit normally, 1 = self-lit (exit signs, lights)
  float specular = 0.0f;         // Fresnel reflectance F0 of the view-dependent reflection of
                                 // the ceiling lights, [0, 1]; 0 = matte (waxed floors ~0.04)
  float shininess = 60.0f;       // gloss: Blinn-Phong exponent, [1, 1000]
  Blend blend = Blend::kOpaque;
};

// What a mesh is, for the renderer's per-pixel surface class image (Views::surface).
enum class SurfaceClass : uint8_t {
  kOther = 0,    // room interiors behind doors, foreign meshes of unknown kind
  kFloor = 1,
  kWall = 2,     // walls and what is built into them (baseboards, corner guards)
  kCeiling = 3,  // ceiling tiles and grid
  kDoor = 4,     // door leaves, frames and their hardware
  kFixture = 5,  // building services: lights, diffusers, sprinklers, detectors, switches,
                 // outlets, pull stations, thermostats, handrails, cabinets
  kProp = 6,     // labelled props (Mesh::label > 0)
};
// The names of the surface classes, by value: other, floor, wall, ceiling, door, fixture, prop.
const std::vector<const char*>& SurfaceClassNames();
const char* ToString(SurfaceClass surface);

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
  std::vector<glm::vec3> colors;     // per-vertex tint (linear RGB, multiplies the albedo of
                                     // lit materials); empty = white
  SurfaceClass surface = SurfaceClass::kOther;  // what it is (Views::surface)
};

// The surface class a mesh has when nothing says otherwise (a glTF node without the
// `surface` extra, a foreign mesh): door leaves (door >= 0) and the builder's door frames
// and handles are doors, labelled meshes props, the builder's room interiors other,
// emissive meshes fixtures, and the rest by its normals in W: all up floor, all down
// ceiling, all horizontal wall, else other. The glTF writer stores a mesh's class only when
// it differs from this, so worlds built before surface classes load with their classes.
SurfaceClass InferSurfaceClass(const Mesh& mesh, const std::vector<Material>& materials);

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

// A ceiling light: a point source for the (baked, diffuse) lighting; with a size, also the
// emitting panel that glossy floors reflect (Material::specular).
struct Light {
  glm::vec3 p_W{0.0f};
  glm::vec3 color{1.0f, 1.0f, 1.0f};
  float intensity = 1.0f;
  glm::vec2 size{0.0f};              // the panel's length (along yaw) and width, m; 0 = a point
  float yaw = 0.0f;                  // the panel's long axis in W, rad
  float panel_z = 0.0f;              // height of the emitting face, m (with a size)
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

// A building fixture (unlabelled; Mesh::label 0): a light, diffuser, sprinkler, detector,
// switch, outlet, pull station, handrail ... as placed by a plan's `dressing`.
struct Fixture {
  std::string kind;                  // e.g. "sprinkler", "light_switch", "troffer_2x4"
  glm::vec3 p_W{0.0f};               // centre
  float yaw = 0.0f;                  // wall fixtures: outward normal in W; ceiling ones: their
                                     // long axis
  glm::vec3 size{0.0f};              // width (along the wall or the long axis), height
                                     // (vertical extent), depth (out of the wall or across), m
  std::string corridor;              // the corridor it belongs to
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
  std::vector<Fixture> fixtures;            // building fixtures (dressed plans only)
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
