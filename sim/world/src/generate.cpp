// Generated buildings (sim/world/generate.h). Every number that is not drawn from the seed is
// a style constant below, with its source; "our estimate" marks those no code or standard gives.
#include "sim/world/generate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "common/format.h"
#include "common/rng.h"

namespace sim {

const std::vector<const char*>& GenerateOptions::StyleNames() {
  static const std::vector<const char*> names = {"office", "school", "lab", "hospital"};
  return names;
}

const std::vector<const char*>& GenerateOptions::SizeNames() {
  static const std::vector<const char*> names = {"small", "medium", "large"};
  return names;
}

void GenerateOptions::Visit(common::OptionsVisitor& v) {
  v.Field("seed", &seed, "every draw, [0, 2147483647]");
  common::VisitEnum(v, "style", &style, StyleNames(), "corridor widths, door spacing, room numbers, finishes");
  common::VisitEnum(v, "size", &size, SizeNames(), "room blocks: small 2 x 1, medium 2 x 2 or 3 x 1, large 3 x 2");
  v.Field("repetitiveness", &repetitiveness, "share of repetitive corridors (cinder block, identical doors), [0, 1]");
  v.Field("spurs", &spurs, "dead-end spurs (stairs) out of the ring, [0, 4]; -1 = 1-2 from the seed");
  v.Field("lobby", &lobby, "an elevator lobby: 1 yes, 0 no, -1 = the style's share of floors");
  v.Field("name", &name, "world name; \"\" = gen_<style>_<seed>");
}

std::string GenerateOptions::Validate() const {
  return common::FirstError({common::CheckRange("seed", seed, 0, 2147483647),
                             common::CheckRange("repetitiveness", repetitiveness, 0, 1),
                             common::CheckRange("spurs", spurs, -1, 4), common::CheckRange("lobby", lobby, -1, 1)});
}

namespace {

using Style = GenerateOptions::Style;

// What a style fixes. Widths: IBC 2018 1020.2 gives minimums (44 in; 72 in in schools with
// more than 100 occupants; 96 in where beds are moved, 407.4.1); the widths are common
// practice above them (our estimate). Door spacing is the room module along the corridor.
struct StyleSpec {
  double width, height;     // m
  double door_spacing;      // m between room doors along one wall
  const char* floor_kind;   // PlanMaterial kind of the floor
  double lobby_share;       // floors with an elevator lobby off the ring
  bool handrails, fire_door;
  double name_plates;       // share of a distinctive corridor's doors with a name plate
};

StyleSpec Spec(Style s) {
  switch (s) {
    case Style::kOffice:    // 6 ft corridors, 12 ft offices, carpet (our estimate)
      return {1.83, 2.74, 3.66, "carpet", 0.7, false, false, 0.7};
    case Style::kSchool:    // 9 ft corridors (IBC minimum 6 ft), 30 ft classrooms
      return {2.74, 3.05, 9.14, "floor_tile", 0.4, false, false, 0.3};
    case Style::kLab:       // 7 ft corridors, 20 ft lab modules (our estimate)
      return {2.13, 2.9, 6.1, "floor_tile", 0.5, false, false, 0.5};
    case Style::kHospital:  // 8 ft (IBC 407.4.1), 14 ft patient rooms, handrails (FGI
                            // Guidelines 2.1-7.2.2.2), a smoke barrier (IBC 407.5)
      return {2.44, 2.74, 4.27, "floor_tile", 1.0, true, true, 0.2};
  }
  return {1.83, 2.74, 3.66, "carpet", 0.7, false, false, 0.7};
}

std::string F(double x) { return common::FormatShortest(std::round(x * 100.0) / 100.0); }

struct Pt { double x, y; };

struct Corridor {
  std::string name;
  Pt a, b;                  // straight, a -> b
  double width;
  bool repetitive = false;
  bool lobby = false, spur = false;
  std::vector<double> junctions;  // distances along a -> b where another corridor meets it
  double length() const { return std::hypot(b.x - a.x, b.y - a.y); }
};

// Wall intervals taken along one side of a corridor (doors, props, the fire door).
struct Wall {
  std::vector<std::pair<double, double>> taken;
  bool Free(double t0, double t1) const {
    for (const auto& [a, b] : taken)
      if (t0 < b && t1 > a) return false;
    return true;
  }
  void Take(double t0, double t1) { taken.emplace_back(t0, t1); }
};

const char* kSurnames[] = {"Adams",  "Baker",  "Chen",   "Diaz",    "Evans",  "Fischer", "Garcia", "Hughes",
                           "Ito",    "Jensen", "Khan",   "Lopez",   "Moreau", "Nakamura", "Okafor", "Patel",
                           "Quinn",  "Rossi",  "Schmidt", "Tanaka", "Usman",  "Varga",   "Weber",  "Young"};
const char* kRooms[] = {"Seminar Room", "Copy Room", "Storage", "Conference", "Reading Room", "Kitchen",
                        "Mail Room",    "Lounge",    "Workshop", "Server Room", "Library",    "Archive"};
const char* kPaints[] = {"#e4dccb", "#c9d2d6", "#efe6c8", "#b9c9dc", "#d8cfc0", "#cdd8c4", "#e6d3c3", "#d0cbd8"};
const char* kDoorColours[] = {"#6b4a2f", "#5d6f48", "#7a2f2f", "#3f566e", "#8a7a5a", "#4d4d55"};
const char* kTitles[] = {"COLLOQUIUM", "OPEN HOUSE", "WORKSHOP", "CAREER FAIR", "LECTURE", "SYMPOSIUM",
                         "BOOK CLUB",  "HACKATHON", "RECITAL",  "BLOOD DRIVE", "SEMINAR",  "EXHIBIT"};

class Generator {
 public:
  explicit Generator(const GenerateOptions& o) : o_(o), spec_(Spec(o.style)), r_(common::Mix(0x67656e77ull ^ static_cast<uint64_t>(o.seed) ^ (static_cast<uint64_t>(o.style) << 40))) {}

  std::string Yaml() {
    Layout();
    Decide();
    std::ostringstream y;
    const std::string style = GenerateOptions::StyleNames()[static_cast<size_t>(o_.style)];
    const std::string name = o_.name.empty() ? "gen_" + style + "_" + std::to_string(o_.seed) : o_.name;
    y << "# " << name << " - generated by `splintr-sim generate-world --seed " << o_.seed << " --style " << style
      << " --size " << GenerateOptions::SizeNames()[static_cast<size_t>(o_.size)] << " --repetitiveness "
      << F(o_.repetitiveness) << "` (sim/world/generate.h).\n"
      << "# A ring of corridors around " << nx_ << " x " << ny_ << " room blocks, " << cross_
      << " cross corridor(s), " << spurs_ << " dead-end spur(s)" << (lobby_ ? ", an elevator lobby" : "")
      << ". Frame W: metres, x east, y north, z up.\n";
    y << "name: " << name << "\nseed: " << o_.seed << "\nambient: 0.35\nplace_spacing: 1.0\n\n";
    y << "materials:\n";
    for (int i = 0; i < 8; ++i) y << "  paint_" << i << ": {kind: smooth, color: \"" << kPaints[i] << "\"}\n";
    y << "  cinder: {kind: cinder_block, color: \"#d9d3c3\"}\n"
      << "  lobby_stone: {kind: smooth, color: \"#b8b6b0\"}\n"
      << "  floor: {kind: " << spec_.floor_kind << ", color: \"" << (std::string(spec_.floor_kind) == "carpet" ? "#7d7f86" : "#c9c2b4")
      << "\"}\n  ceiling: {kind: ceiling_tile, color: \"#ecebe6\"}\n\n";
    y << "corridors:\n";
    for (const Corridor& c : corridors_) {
      const std::string left = c.lobby ? "lobby_stone" : c.repetitive ? "cinder" : paint_[&c - corridors_.data()].first;
      const std::string right = c.lobby ? "lobby_stone" : c.repetitive ? "cinder" : paint_[&c - corridors_.data()].second;
      y << "  - {name: " << c.name << ", points: [[" << F(c.a.x) << ", " << F(c.a.y) << "], [" << F(c.b.x) << ", "
        << F(c.b.y) << "]], width: " << F(c.width) << ", height: " << F(spec_.height) << ",\n     left: " << left
        << ", right: " << right << ", floor: floor, ceiling: ceiling, light_spacing: 3.05}\n";
    }
    y << "\ndoors:\n" << doors_.str();
    y << "\nprops:\n" << props_.str();
    y << "\ndressing:" << (spec_.handrails ? "\n  fixtures: {handrails: both}\n" : " {}\n");
    return y.str();
  }

 private:
  double U(double lo, double hi) { return r_.Uniform(lo, hi); }
  bool Chance(double p) { return r_.Uniform() < p; }
  int Below(int n) { return static_cast<int>(r_.Below(static_cast<uint64_t>(n))); }
  double Snap(double x) { return std::round(x * 2.0) / 2.0; }  // 0.5 m

  // The ring around nx x ny blocks, the cross corridors, the spurs and the lobby.
  void Layout() {
    switch (o_.size) {
      case GenerateOptions::Size::kSmall: nx_ = 2, ny_ = 1; break;
      case GenerateOptions::Size::kMedium: Chance(0.5) ? (nx_ = 2, ny_ = 2) : (nx_ = 3, ny_ = 1); break;
      case GenerateOptions::Size::kLarge: nx_ = 3, ny_ = 2; break;
    }
    std::vector<double> xs{0}, ys{0};
    for (int i = 0; i < nx_; ++i) xs.push_back(xs.back() + Snap(U(14, 22)));
    for (int j = 0; j < ny_; ++j) ys.push_back(ys.back() + Snap(U(9, 14)));
    const double X = xs.back(), Y = ys.back(), w = spec_.width;
    auto add = [&](const std::string& n, Pt a, Pt b, double width) {
      Corridor c;
      c.name = n, c.a = a, c.b = b, c.width = width;
      corridors_.push_back(c);
      return static_cast<int>(corridors_.size()) - 1;
    };
    // The ring, counter-clockwise: its left walls face the blocks, its right walls the facade.
    const int south = add("ring_south", {0, 0}, {X, 0}, w), east = add("ring_east", {X, 0}, {X, Y}, w);
    const int north = add("ring_north", {X, Y}, {0, Y}, w), west = add("ring_west", {0, Y}, {0, 0}, w);
    for (const int c : {south, east, north, west}) {
      corridors_[c].junctions.push_back(0);
      corridors_[c].junctions.push_back(corridors_[c].length());
    }
    // Cross corridors along the interior grid lines (loops, junctions): each with probability
    // 0.7, at least one in a medium or large building; a small one's single line with 0.5.
    std::vector<std::pair<bool, int>> lines;  // (vertical, index)
    for (int i = 1; i < nx_; ++i) lines.push_back({true, i});
    for (int j = 1; j < ny_; ++j) lines.push_back({false, j});
    std::vector<bool> keep;
    for (size_t k = 0; k < lines.size(); ++k) keep.push_back(Chance(o_.size == GenerateOptions::Size::kSmall ? 0.5 : 0.7));
    if (o_.size != GenerateOptions::Size::kSmall && std::none_of(keep.begin(), keep.end(), [](bool b) { return b; }))
      keep[static_cast<size_t>(Below(static_cast<int>(keep.size())))] = true;
    std::vector<int> verticals, horizontals;
    for (size_t k = 0; k < lines.size(); ++k) {
      if (!keep[k]) continue;
      const auto [vertical, i] = lines[k];
      ++cross_;
      if (vertical) {
        const double x = xs[static_cast<size_t>(i)];
        const int c = add("cross_v" + std::to_string(i), {x, 0}, {x, Y}, w);
        corridors_[c].junctions = {0, Y};
        corridors_[south].junctions.push_back(x);
        corridors_[north].junctions.push_back(X - x);
        verticals.push_back(c);
      } else {
        const double y = ys[static_cast<size_t>(i)];
        const int c = add("cross_h" + std::to_string(i), {0, y}, {X, y}, w);
        corridors_[c].junctions = {0, X};
        corridors_[east].junctions.push_back(y);
        corridors_[west].junctions.push_back(Y - y);
        horizontals.push_back(c);
      }
    }
    for (const int v : verticals)
      for (const int h : horizontals) {  // crossings
        corridors_[v].junctions.push_back(corridors_[h].a.y);
        corridors_[h].junctions.push_back(corridors_[v].a.x);
      }
    // Spurs (stairs at their ends) and the lobby, out of the ring's facade walls, each on a
    // ring side at least 3 m from its junctions.
    spurs_ = o_.spurs >= 0 ? o_.spurs : 1 + Below(2);
    lobby_ = o_.lobby >= 0 ? o_.lobby == 1 : Chance(spec_.lobby_share);
    const int ring[4] = {south, east, north, west};
    for (int k = 0; k < spurs_ + (lobby_ ? 1 : 0); ++k) {
      const bool is_lobby = lobby_ && k == spurs_;
      for (int attempt = 0; attempt < 40; ++attempt) {
        const int side = ring[Below(4)];
        Corridor& r = corridors_[side];
        const double L = r.length(), t = Snap(U(4, L - 4));
        const double clear = (is_lobby ? 3.05 : w) / 2 + 3.0;
        if (std::any_of(r.junctions.begin(), r.junctions.end(), [&](double j) { return std::fabs(j - t) < clear; }))
          continue;
        const double dx = (r.b.x - r.a.x) / L, dy = (r.b.y - r.a.y) / L;
        const Pt p{r.a.x + dx * t, r.a.y + dy * t};
        const Pt out{dy, -dx};  // the right of travel: the facade
        const double len = is_lobby ? 6.0 : Snap(U(5, 8));
        const int c = add(is_lobby ? "lobby" : "spur_" + std::to_string(k + 1), p,
                          {p.x + out.x * (len + w / 2), p.y + out.y * (len + w / 2)}, is_lobby ? 3.05 : w);
        corridors_[c].spur = !is_lobby;
        corridors_[c].lobby = is_lobby;
        corridors_[c].junctions = {0};
        corridors_[side].junctions.push_back(t);
        break;
      }
    }
  }

  // Which corridors repeat; then each corridor's doors and props.
  void Decide() {
    for (Corridor& c : corridors_) c.repetitive = !c.lobby && Chance(o_.repetitiveness);
    for (size_t i = 0; i < corridors_.size(); ++i) {
      const int a = Below(8);
      paint_.push_back({"paint_" + std::to_string(a), "paint_" + std::to_string(Chance(0.5) ? a : (a + 1 + Below(7)) % 8)});
    }
    const int floor = 1 + Below(4);
    int wing = 0, room = 0;
    bool fire_door_placed = !spec_.fire_door, fountain = false;
    // The smoke barrier (hospital): a fire door across the longest ring side, mid-way.
    int longest = 0;
    for (int k = 1; k < 4; ++k)
      if (corridors_[k].length() > corridors_[longest].length()) longest = k;
    for (size_t ci = 0; ci < corridors_.size(); ++ci) {
      Corridor& c = corridors_[ci];
      const double L = c.length();
      Wall walls[2];
      auto near_junction = [&](double t0, double t1) {
        for (double j : c.junctions)
          if (t1 > j - (spec_.width / 2 + 0.8) && t0 < j + (spec_.width / 2 + 0.8)) return true;
        return false;
      };
      for (Wall& wl : walls) wl.Take(-10, 0.8), wl.Take(L - 0.8, L + 10);  // the ends
      if (!fire_door_placed && static_cast<int>(ci) == longest) {
        for (double t = L / 2; t < L - 3; t += 0.5) {
          if (near_junction(t - 0.3, t + 1.5)) continue;
          props_ << "  - {kind: fire_door, corridor: " << c.name << ", at: " << F(t) << ", name: \"smoke barrier door\"}\n";
          for (Wall& wl : walls) wl.Take(t - 0.3, t + 1.5);
          fire_door_placed = true;
          break;
        }
      }
      if (c.lobby) {
        // Two elevators on each wall (1.1 m doors), the exit sign at the far end.
        for (int side = 0; side < 2; ++side)
          for (const double t : {1.9, 4.3}) {
            props_ << "  - {kind: elevator_door, corridor: " << c.name << ", side: " << (side ? "right" : "left")
                   << ", at: " << F(t) << ", name: \"elevator " << (side ? "B" : "A") << (t < 3 ? "1" : "2") << "\"}\n";
            walls[side].Take(t - 0.75, t + 0.75);
          }
        props_ << "  - {kind: sign, corridor: " << c.name << ", side: left, at: 3.1, title: \"FLOOR " << floor
               << "\", name: \"lobby floor sign\", z: 2.0}\n";
        continue;
      }
      // Room doors: the style's module, a little jitter, none near a junction or an end.
      const char letter = static_cast<char>('A' + wing++ % 26);
      for (int side = 0; side < 2; ++side) {
        if (c.spur && side == 1) continue;  // a stair spur: rooms on one side only
        for (double t = U(1.5, 1.5 + spec_.door_spacing); t < L - 1.5; t += spec_.door_spacing) {
          const double at = t + (c.repetitive ? 0.0 : U(-0.3, 0.3));
          if (near_junction(at - 0.8, at + 0.8) || !walls[side].Free(at - 0.8, at + 0.8)) continue;
          walls[side].Take(at - 0.8, at + 0.8);
          ++room;
          std::string number;
          switch (o_.style) {
            case Style::kOffice: number = std::to_string(floor * 100 + 2 * room + side); break;
            case Style::kSchool: number = std::string(1, letter) + std::to_string(floor * 100 + room % 100); break;
            case Style::kLab: {
              char b[32];
              std::snprintf(b, sizeof(b), "%d.%03d", floor, room);
              number = b;
              break;
            }
            case Style::kHospital: number = std::to_string(floor * 1000 + room); break;
          }
          doors_ << "  - {corridor: " << c.name << ", side: " << (side ? "right" : "left") << ", at: " << F(at)
                 << ", number: \"" << number << "\"";
          if (!c.repetitive) {
            if (Chance(spec_.name_plates)) {
              if (Chance(0.6))
                doors_ << ", name: \"Dr. " << static_cast<char>('A' + Below(26)) << ". " << kSurnames[Below(24)] << "\"";
              else
                doors_ << ", name: \"" << kRooms[Below(12)] << "\"";
            }
            doors_ << ", color: \"" << kDoorColours[Below(6)] << "\"";
            const double s = U(0, 1);
            if (s < 0.12) doors_ << ", state: open";
            else if (s < 0.25) doors_ << ", state: ajar";
          } else {
            doors_ << ", color: \"#6b4a2f\"";
          }
          if (Chance(0.5)) doors_ << ", hinge: end";
          doors_ << "}\n";
        }
      }
      // Props in the free wall between the doors.
      auto place = [&](int side, double width, auto&& emit) {
        for (int attempt = 0; attempt < 12; ++attempt) {
          const double at = Snap(U(1.0 + width / 2, L - 1.0 - width / 2) * 2) / 2;
          if (near_junction(at - width / 2, at + width / 2) || !walls[side].Free(at - width / 2 - 0.2, at + width / 2 + 0.2))
            continue;
          walls[side].Take(at - width / 2 - 0.2, at + width / 2 + 0.2);
          emit(at);
          return true;
        }
        return false;
      };
      const std::string cn = c.name;
      auto side_name = [](int s) { return s ? "right" : "left"; };
      // Fire extinguishers: at most 75 ft (22.9 m) of travel to one (NFPA 10 6.2.1.1).
      for (double t = 0; t < L; t += 22.9) {
        const int side = Below(2);
        place(side, 0.3, [&](double at) {
          props_ << "  - {kind: fire_extinguisher, corridor: " << cn << ", side: " << side_name(side) << ", at: " << F(at)
                 << "}\n";
        });
      }
      if (c.spur) {  // the stair at the end: an exit sign over its door
        props_ << "  - {kind: exit_sign, corridor: " << cn << ", side: left, at: " << F(L - 0.5) << ", z: 2.45}\n";
        continue;
      }
      if (c.repetitive) continue;
      // A distinctive corridor: posters, a flyer board, furniture, a fountain per building.
      const int posters = 1 + static_cast<int>(L / 8.0);
      for (int k = 0; k < posters; ++k) {
        const int side = Below(2);
        place(side, 0.6, [&](double at) {
          props_ << "  - {kind: poster, corridor: " << cn << ", side: " << side_name(side) << ", at: " << F(at)
                 << ", title: \"" << kTitles[Below(12)] << "\", photo: auto, text_source: fortunes, font: auto}\n";
        });
      }
      if (Chance(o_.style == Style::kSchool ? 1.0 : 0.6)) {
        const int side = Below(2);
        place(side, 1.2, [&](double at) {
          props_ << "  - {kind: bulletin_board, corridor: " << cn << ", side: " << side_name(side) << ", at: " << F(at)
                 << ", flyers: " << 8 + Below(13) << "}\n";
        });
      }
      // Furniture small enough for the corridor (bins, plants; benches where it is wide).
      const int pieces = Below(3);
      for (int k = 0; k < pieces; ++k) {
        const int side = Below(2), kind = Below(spec_.width >= 2.4 ? 3 : 2);
        const char* catalog = kind == 0 ? "BlendSwap-CC-0" : kind == 1 ? "Scopia" : "BlendSwap-CC-0";
        const char* model = kind == 0 ? "Dustbin" : kind == 1 ? "Plant" : "\"Blend Swap CC-0#bench\"";
        const double width = kind == 2 ? 1.8 : 0.6;
        place(side, width, [&](double at) {
          props_ << "  - {kind: model, corridor: " << cn << ", side: " << side_name(side) << ", at: " << F(at)
                 << ", catalog: " << catalog << ", model: " << model << "}\n";
        });
      }
      if (!fountain) {
        const int side = Below(2);
        fountain = place(side, 0.6, [&](double at) {
          props_ << "  - {kind: water_fountain, corridor: " << cn << ", side: " << side_name(side) << ", at: " << F(at)
                 << "}\n";
        });
      }
    }
  }

  const GenerateOptions& o_;
  StyleSpec spec_;
  common::SplitMix64 r_;
  int nx_ = 1, ny_ = 1, cross_ = 0, spurs_ = 0;
  bool lobby_ = false;
  std::vector<Corridor> corridors_;
  std::vector<std::pair<std::string, std::string>> paint_;  // per corridor: left, right
  std::ostringstream doors_, props_;
};

}  // namespace

std::string GeneratePlanYaml(const GenerateOptions& options) {
  common::ThrowIfInvalid(options.Validate(), "generate-world", "");
  return Generator(options).Yaml();
}

}  // namespace sim
