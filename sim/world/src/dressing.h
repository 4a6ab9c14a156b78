// The dressed build of a plan (sim/world/dressing.h): materials built element by element,
// drop ceilings, fixtures, door hardware and decals, added to the plan builder's meshes.
//
// Why elements and not one large texture per wall: a unique texture per wall piece at the
// webcam's resolution (~3 mm texels) would be tens of MB per world. Instead every block and
// tile is its own quad that picks one of a few variant textures from a small atlas, a flip
// (four orientations of a block, eight of a square tile) and a tone (a vertex colour), and
// gets its own joint widths; stains, scuffs, drips and grime are multiply-blended decals
// placed by seeded draws. No two stretches of wall share the same arrangement, so a wall's
// appearance does not repeat along a corridor, while the atlases stay a few hundred kB.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include <glm/glm.hpp>
#include <opencv2/core.hpp>

#include "builder.h"
#include "sim/world/build.h"

namespace sim::internal {

// ---- Textures (dressing_textures.cpp) ----

// A texture atlas of `variants` cells of cell_w x cell_h pixels, cols x rows.
struct AtlasLayout {
  int variants = 1, cols = 1, rows = 1, cell_w = 1, cell_h = 1;
};
AtlasLayout MakeLayout(int variants, int cell_w, int cell_h);
cv::Rect AtlasCell(const AtlasLayout& a, int variant);

cv::Mat BlockAtlas(const cv::Vec3f& rgb, const AtlasLayout& a, uint64_t seed);
cv::Mat MortarTexture(const cv::Vec3f& rgb, uint64_t seed, int size);
cv::Mat FloorTileAtlas(const cv::Vec3f& rgb, const AtlasLayout& a, uint64_t seed);
cv::Mat CeilingTileAtlas(const cv::Vec3f& rgb, const AtlasLayout& a, int replaced, uint64_t seed);

// The cells of the decal atlas (4 x 4 cells of 128 px; multiply factors, white = none).
enum class DecalKind {
  kScuff0, kScuff1, kScuff2, kStain0, kStain1, kWaterStain0, kWaterStain1, kDrip0, kDrip1,
  kSmudge0, kSmudge1, kTouchup0, kTouchup1, kRust
};
constexpr int kDecalKinds = 14;
cv::Mat DecalAtlas(uint64_t seed);
cv::Mat DirtBandTexture(uint64_t seed, int w, int h);

cv::Mat TrofferTexture(bool parabolic, int cells_across, int cells_along, int w, int h);
cv::Mat SupplyDiffuserTexture(int size);
cv::Mat ReturnGrilleTexture(int size);
cv::Mat SpeakerGrilleTexture(int size);
cv::Mat DetectorTexture(int size);
cv::Mat AccessDoorTexture(const cv::Vec3f& rgb, int size);
cv::Mat PullStationTexture(int w, int h);
cv::Mat StrobeTexture(int w, int h);
cv::Mat ThermostatTexture(int w, int h);
cv::Mat PanelDoorTexture(int w, int h);
cv::Mat CabinetTexture(int w, int h);
cv::Mat WallPlateTexture(bool outlet, int w, int h);
cv::Mat CardReaderTexture(int w, int h);
cv::Mat BrushedSteelTexture(uint64_t seed, int w, int h);

// ---- The dressed build (dressing.cpp) ----

// A plan material with every dressed key resolved to its value (PlanMaterial's defaults).
struct DressedMaterial {
  std::string name, kind;          // kind: PlanMaterial::KindNames()
  cv::Vec3f color{0.8f, 0.8f, 0.8f};
  glm::vec2 element{0.0f};         // m
  float joint = 0.0f;              // m
  cv::Vec3f joint_color{0.6f, 0.6f, 0.6f};
  int variants = 1;
  float tone = 0.0f;
  float specular = 0.0f, shininess = 40.0f;
  float tile = 1.0f;               // m per texture tile of the plain texture (smooth, carpet)
};
DressedMaterial ResolveMaterial(const PlanMaterial& m);

// A door as AddDoor built it, for its hardware and the fixtures beside it.
struct DoorSite {
  int corridor = 0, seg = 0, side = 0;
  int door = 0;                    // index into World::doors
  WallLine wl{};
  float t0 = 0, t1 = 0;            // the opening along the wall line
  float height = 2.1f;             // of the opening
  bool hinge_end = false;
  glm::mat4 X_WM{1.0f};            // the leaf frame (x hinge -> latch, z up, +y = sgn * room)
  float sgn = 1.0f;
  cv::Vec3f color{0.5f, 0.4f, 0.3f};
};

class Dresser {
 public:
  // Everything is borrowed (not owned) and must outlive the dresser.
  Dresser(const Plan& plan, Builder* builder, const std::vector<Segment>* segments,
          const std::vector<Corridor>* corridors);

  // Whether a corridor is dressed (the plan has a dressing and the corridor's is enabled).
  bool Dressed(int corridor) const;

  // One wall rectangle t0..t1 x z0..z1 of a wall line (instead of the plain textured quad):
  // blocks on recessed mortar, or tone-varied paint. `line` identifies the wall line (same
  // line, same blocks, so pieces around a door continue one another).
  void WallRect(uint64_t line, const WallLine& wl, float t0, float t1, float z0, float z1, float height,
                const std::string& material);
  // A kept piece t0..t1 of a wall line with the door openings in it; an end is convex where
  // another corridor's space clipped it. Gets a base, a ceiling trim, corner guards, and later
  // (Finish) fixtures and decals.
  void WallPiece(int corridor, int seg, int side, uint64_t line, const WallLine& wl, float t0, float t1,
                 bool convex0, bool convex1, float height, const std::vector<Opening>& openings,
                 const std::string& material);
  // The floor, drop ceiling and ceiling lights of a segment (instead of the plain ones).
  void FloorAndCeiling(int seg);
  // The material of the room behind a door (lit or dark) and the door's hardware: lever
  // handles, kick plate, vision lite, closer (the leaf itself included).
  int RoomMaterial(const DoorSite& site);
  void DoorLeaf(const DoorSite& site, float width, float height);
  // A lit room's ceiling light, on its closet ceiling `top` (a quad c0..c1 along the wall, `depth` deep).
  void RoomLight(const DoorSite& site, glm::vec2 c0, glm::vec2 c1, glm::vec2 into, float depth, float top);
  void AddDoorSite(const DoorSite& site) { doors_.push_back(site); }
  // Wall space taken by something else (a prop, a plate), t and z ranges on a wall line.
  void Occupy(int seg, int side, float t0, float t1, float z0, float z1, const std::string& kind);
  // After every prop: the wall fixtures, then the decals.
  void Finish();

 private:
  struct Piece {
    int corridor, seg, side;
    uint64_t line;
    WallLine wl;
    float t0, t1, height;
    bool convex0, convex1;
    std::vector<Opening> openings;
    std::string material;
  };
  struct Taken { float t0, t1, z0, z1; std::string kind; };
  struct Cell;

  const PlanDressing& D(int corridor) const;
  const DressedMaterial& Mat(const std::string& name) const;
  int MaterialIndex(const std::string& name, const std::function<cv::Mat()>& texture, glm::vec3 color,
                    float emissive = 0.0f);
  Mesh& MeshOf(int material, SurfaceClass surface, bool collides = false, int door = -1);
  void AddFixture(const std::string& kind, glm::vec3 p, float yaw, glm::vec3 size, int corridor);

  // Walls
  void BlockRect(uint64_t line, const WallLine& wl, float t0, float t1, float z0, float z1, const DressedMaterial& m);
  void PaintRect(uint64_t line, const WallLine& wl, float t0, float t1, float z0, float z1, const DressedMaterial& m);
  bool Free(int seg, int side, float t0, float t1, float z0, float z1) const;
  bool PlaceOnWall(int seg, int side, float t, float w, float z, float h, float max_shift, float* placed);
  bool AlongToWall(int corridor, float s, int* seg, float* t) const;
  void WallBox(const std::string& kind, int corridor, int seg, int side, float t, float z, glm::vec3 size,
               int face_material, int body_material);
  void PlaceWallFixtures();
  void PlaceHandrails();
  void PlaceDecals();
  void Decal(Mesh& m, const WallLine& wl, float t, float z, float w, float h, float offset, DecalKind kind,
             bool flip);

  // Floors and ceilings
  std::vector<std::array<float, 4>> Owned(int seg, std::array<float, 4> rect) const;
  void Floor(int seg);
  void Ceiling(int seg);

  const Plan& plan_;
  Builder& b_;
  const std::vector<Segment>& segs_;
  const std::vector<Corridor>& corridors_;
  std::map<std::string, DressedMaterial> materials_;
  std::vector<Piece> pieces_;
  std::map<std::pair<int, int>, std::vector<Taken>> taken_;  // (segment, side) -> wall space in use
  std::vector<DoorSite> doors_;
  struct Grime { int seg, side; float t, z, size; };
  std::vector<Grime> grime_;                                  // hand grime to put around switches
  std::vector<glm::vec2> fixture_lights_;                     // every troffer placed, on or off
};

}  // namespace sim::internal
