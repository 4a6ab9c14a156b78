// The `dressing:` schema of a plan (sim/world/dressing.h): its keys through the options
// visitor and the range checks.
#include "common/options.h"
#include "internal.h"
#include "sim/world/dressing.h"

namespace sim {
namespace {

std::string CheckFraction(const char* key, double value) { return common::CheckRange(key, value, 0, 1); }


}  // namespace

const std::vector<const char*>& HandrailsNames() {
  static const std::vector<const char*> names = {"none", "left", "right", "both"};
  return names;
}

void PlanDressing::Walls::Visit(common::OptionsVisitor& v) {
  v.Field("baseboard_height", &baseboard_height, "m, [0, 0.3]; 0 = none; 4 in cove base (ASTM F1861)");
  v.Field("baseboard_color", &baseboard_color, "[r, g, b] or \"#rrggbb\"; [] = black rubber");
  v.Field("corner_guard_height", &corner_guard_height, "m, [0, 3]; 0 = none; 48 in at outside corners");
  v.Field("corner_guard_leg", &corner_guard_leg, "m, [0.01, 0.15]; 1.5 in legs");
  v.Field("wall_angle", &wall_angle, "7/8 in wall angle where the drop ceiling meets the wall");
  v.Field("scuffs_per_m", &scuffs_per_m, "scuff decals per metre of wall, [0, 10]");
  v.Field("stains_per_m", &stains_per_m, "stain decals per metre of wall, [0, 5]");
  v.Field("drips_per_m", &drips_per_m, "paint drips per metre of painted block wall, [0, 5]");
  v.Field("touchups_per_m", &touchups_per_m, "repainted patches per metre of wall, [0, 5]");
  v.Field("dirt", &dirt, "grime band above the base, [0, 1]");
  v.Field("grime", &grime, "hand grime around levers and switches, [0, 1]");
}

std::string PlanDressing::Walls::Validate() const {
  return common::FirstError({common::CheckRange("baseboard_height", baseboard_height, 0, 0.3),
                             internal::CheckColour("baseboard_color", baseboard_color),
                             common::CheckRange("corner_guard_height", corner_guard_height, 0, 3),
                             common::CheckRange("corner_guard_leg", corner_guard_leg, 0.01, 0.15),
                             common::CheckRange("scuffs_per_m", scuffs_per_m, 0, 10),
                             common::CheckRange("stains_per_m", stains_per_m, 0, 5),
                             common::CheckRange("drips_per_m", drips_per_m, 0, 5),
                             common::CheckRange("touchups_per_m", touchups_per_m, 0, 5), CheckFraction("dirt", dirt),
                             CheckFraction("grime", grime)});
}

void PlanDressing::Floor::Visit(common::OptionsVisitor& v) {
  v.Field("wear", &wear, "darkening and dulling of the traffic lane, [0, 1]");
}

std::string PlanDressing::Floor::Validate() const { return CheckFraction("wear", wear); }

void PlanDressing::Ceiling::Visit(common::OptionsVisitor& v) {
  v.Field("stained_fraction", &stained_fraction, "tiles with a water stain, [0, 1]");
  v.Field("sagging_fraction", &sagging_fraction, "tiles bowed or unseated, [0, 1]");
  v.Field("replaced_fraction", &replaced_fraction, "tiles of a newer, whiter pattern, [0, 1]");
  v.Field("sag", &sag, "m, [0, 0.05]; largest drop of a sagging tile");
  v.Field("access_fraction", &access_fraction, "tiles swapped for a steel access panel, [0, 1]");
  v.Field("troffer_2x2_fraction", &troffer_2x2_fraction, "2 x 2 ft troffers instead of 2 x 4 ft, [0, 1]");
  v.Field("lights_off_fraction", &lights_off_fraction, "troffers switched off, [0, 1]");
  v.Field("parabolic_fraction", &parabolic_fraction, "troffers with parabolic louvres, [0, 1]");
  v.Field("sprinkler_spacing", &sprinkler_spacing, "m, [1.83, 4.57] (NFPA 13 light hazard)");
  v.Field("smoke_detector_spacing", &smoke_detector_spacing, "m, [1, 30] (NFPA 72: 30 ft nominal)");
  v.Field("speaker_spacing", &speaker_spacing, "m, [1, 50]");
  v.Field("supply_spacing", &supply_spacing, "m, [1, 50]; 2 x 2 ft supply diffusers");
  v.Field("return_spacing", &return_spacing, "m, [1, 100]; 2 x 2 ft return grilles");
}

std::string PlanDressing::Ceiling::Validate() const {
  return common::FirstError(
      {CheckFraction("stained_fraction", stained_fraction), CheckFraction("sagging_fraction", sagging_fraction),
       CheckFraction("replaced_fraction", replaced_fraction), common::CheckRange("sag", sag, 0, 0.05),
       CheckFraction("access_fraction", access_fraction), CheckFraction("troffer_2x2_fraction", troffer_2x2_fraction),
       CheckFraction("lights_off_fraction", lights_off_fraction),
       CheckFraction("parabolic_fraction", parabolic_fraction),
       common::CheckRange("sprinkler_spacing", sprinkler_spacing, 1.83, 4.57),
       common::CheckRange("smoke_detector_spacing", smoke_detector_spacing, 1, 30),
       common::CheckRange("speaker_spacing", speaker_spacing, 1, 50),
       common::CheckRange("supply_spacing", supply_spacing, 1, 50),
       common::CheckRange("return_spacing", return_spacing, 1, 100)});
}

void PlanDressing::Fixtures::Visit(common::OptionsVisitor& v) {
  v.Field("switch_fraction", &switch_fraction, "doors with a corridor-side light switch, [0, 1]");
  v.Field("switch_height", &switch_height, "m, centre, [0.38, 1.22] (ADA 308.2)");
  v.Field("card_reader_fraction", &card_reader_fraction, "doors with a card reader, [0, 1]");
  v.Field("outlet_spacing", &outlet_spacing, "m, [0.5, 100] (NEC 210.52(A): 12 ft)");
  v.Field("outlet_height", &outlet_height, "m, centre, [0.38, 1.22]");
  v.Field("pull_station_height", &pull_station_height, "m, centre, [1.07, 1.22] (NFPA 72: 42-48 in)");
  v.Field("strobe_spacing", &strobe_spacing, "m, [3, 30.5] (NFPA 72 corridors: 100 ft)");
  v.Field("strobe_height", &strobe_height, "m, lens centre, [2.03, 2.44] (NFPA 72: 80-96 in)");
  v.Field("thermostat_spacing", &thermostat_spacing, "m, [1, 100]");
  v.Field("thermostat_height", &thermostat_height, "m, centre, [0.38, 1.22] (ADA 308.2)");
  v.Field("panel_spacing", &panel_spacing, "m, [1, 500]; flush electrical panelboards");
  v.Field("access_panel_spacing", &access_panel_spacing, "m, [1, 500]; 12 x 12 in wall access doors");
  v.Field("cabinet_spacing", &cabinet_spacing, "m, [1, 500]; AED / first-aid wall cabinets");
  common::VisitEnum(v, "handrails", &handrails, HandrailsNames(), "walls with a handrail");
  v.Field("handrail_height", &handrail_height, "m, top of the rail, [0.865, 0.965] (ADA 505.4)");
}

std::string PlanDressing::Fixtures::Validate() const {
  return common::FirstError({CheckFraction("switch_fraction", switch_fraction),
                             common::CheckRange("switch_height", switch_height, 0.38, 1.22),
                             CheckFraction("card_reader_fraction", card_reader_fraction),
                             common::CheckRange("outlet_spacing", outlet_spacing, 0.5, 100),
                             common::CheckRange("outlet_height", outlet_height, 0.38, 1.22),
                             common::CheckRange("pull_station_height", pull_station_height, 1.07, 1.22),
                             common::CheckRange("strobe_spacing", strobe_spacing, 3, 30.5),
                             common::CheckRange("strobe_height", strobe_height, 2.03, 2.44),
                             common::CheckRange("thermostat_spacing", thermostat_spacing, 1, 100),
                             common::CheckRange("thermostat_height", thermostat_height, 0.38, 1.22),
                             common::CheckRange("panel_spacing", panel_spacing, 1, 500),
                             common::CheckRange("access_panel_spacing", access_panel_spacing, 1, 500),
                             common::CheckRange("cabinet_spacing", cabinet_spacing, 1, 500),
                             common::CheckRange("handrail_height", handrail_height, 0.865, 0.965)});
}

void PlanDressing::Doors::Visit(common::OptionsVisitor& v) {
  v.Field("kick_plate_fraction", &kick_plate_fraction, "doors with a kick plate, [0, 1]");
  v.Field("kick_plate_height", &kick_plate_height, "m, [0.1, 0.6]; 10 in (BHMA A156.6)");
  v.Field("vision_fraction", &vision_fraction, "doors with a vision lite, [0, 1]");
  v.Field("vision_size", &vision_size, "[w, h] of the glass, m, each [0.05, 1]");
  v.Field("vision_sill", &vision_sill, "m, bottom of the glass, [0.5, 1.5] (ADA 404.2.11: 43 in)");
  v.Field("lit_room_fraction", &lit_room_fraction, "rooms behind doors with their lights on, [0, 1]");
  v.Field("closer_fraction", &closer_fraction, "doors with a closer on the corridor side, [0, 1]");
}

std::string PlanDressing::Doors::Validate() const {
  std::string e = common::FirstError(
      {CheckFraction("kick_plate_fraction", kick_plate_fraction),
       common::CheckRange("kick_plate_height", kick_plate_height, 0.1, 0.6),
       CheckFraction("vision_fraction", vision_fraction), common::CheckRange("vision_sill", vision_sill, 0.5, 1.5),
       CheckFraction("lit_room_fraction", lit_room_fraction), CheckFraction("closer_fraction", closer_fraction)});
  if (e.empty() && (vision_size.size() != 2 || vision_size[0] < 0.05 || vision_size[0] > 1 || vision_size[1] < 0.05 ||
                    vision_size[1] > 1))
    e = "vision_size = <list>: expected [w, h], each in [0.05, 1] m";
  // The lite must fit in a 2.1 m leaf above the kick plate.
  if (e.empty() && vision_size.size() == 2 && vision_sill + vision_size[1] > 2.0)
    e = "vision_size = <list>: the lite's top (vision_sill + h) must stay below 2.0 m";
  return e;
}

void PlanDressing::Visit(common::OptionsVisitor& v) {
  v.Field("enabled", &enabled, "dress the corridors (a corridor's false leaves it undressed)");
  v.Section("walls", "base, corner guards, ceiling trim, wear decals", [this](common::OptionsVisitor& s) { walls.Visit(s); });
  v.Section("floor", "traffic wear", [this](common::OptionsVisitor& s) { floor.Visit(s); });
  v.Section("ceiling", "drop ceiling: tiles, lights, services", [this](common::OptionsVisitor& s) { ceiling.Visit(s); });
  v.Section("fixtures", "wall fixtures", [this](common::OptionsVisitor& s) { fixtures.Visit(s); });
  v.Section("doors", "door hardware, rooms behind", [this](common::OptionsVisitor& s) { doors.Visit(s); });
}

std::string PlanDressing::Validate() const {
  return common::FirstError({common::Prefixed("walls", walls.Validate()), common::Prefixed("floor", floor.Validate()),
                             common::Prefixed("ceiling", ceiling.Validate()),
                             common::Prefixed("fixtures", fixtures.Validate()),
                             common::Prefixed("doors", doors.Validate())});
}

}  // namespace sim
