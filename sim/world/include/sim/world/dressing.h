// A plan's `dressing`: what makes a corridor look like a real institutional building —
// surface wear, a drop ceiling with its services, wall fixtures and door hardware. It is
// opt-in: a plan without a `dressing:` section builds exactly as before (byte for byte),
// one with it (even `dressing: {}`) builds every corridor dressed with the defaults below,
// and a corridor's own `dressing:` overrides the plan's key by key (`enabled: false` leaves
// that corridor undressed). Every placement is a seeded draw from the plan's seed.
//
// Defaults come from US codes, standards and product practice, cited at each member; where
// no source gives a number it says "our estimate". Units: metres, fractions in [0, 1],
// densities per metre of wall or corridor, spacings along the corridor's centre line.
#pragma once

#include <string>
#include <vector>

#include "common/options.h"

namespace sim {

struct PlanDressing {
  bool enabled = true;                       // dress this corridor

  // Walls: base, corner protection, ceiling trim, wear decals.
  struct Walls {
    double baseboard_height = 0.1016;        // m, [0, 0.3]; 0 = none. 4 in rubber/vinyl wall base,
                                             // the common height of ASTM F1861 Type TV/TP cove base
    std::vector<double> baseboard_color;     // [r, g, b]; [] = black rubber (0.07, 0.07, 0.07)
    double corner_guard_height = 1.22;       // m, [0, 3]; 0 = none. 48 in guards at outside corners
                                             // (the usual stock length of stainless/vinyl guards)
    double corner_guard_leg = 0.038;         // m, [0.01, 0.15]; 1.5 in legs (stock 1.5 x 1.5 in angle)
    bool wall_angle = true;                  // 7/8 in steel wall angle where the drop ceiling meets
                                             // the wall (ASTM C636 perimeter support, 22 mm legs)
    double scuffs_per_m = 0.8;               // /m of wall, [0, 10]; cart and shoe scuffs below 1 m
                                             // (our estimate from photographs of school corridors)
    double stains_per_m = 0.06;              // /m, [0, 5]; splashes and water marks (our estimate)
    double drips_per_m = 0.05;               // /m, [0, 5]; paint runs on painted block (our estimate)
    double touchups_per_m = 0.08;            // /m, [0, 5]; repainted patches of a slightly different
                                             // shade (our estimate)
    double dirt = 0.5;                       // [0, 1]; strength of the grime band above the base
    double grime = 0.5;                      // [0, 1]; hand grime around levers, switches, push plates
    void Visit(common::OptionsVisitor& v);
    std::string Validate() const;
  } walls;

  // Floors: wear of the traffic lane.
  struct Floor {
    double wear = 0.5;                       // [0, 1]; darkening and dulling of the centre lane
    void Visit(common::OptionsVisitor& v);
    std::string Validate() const;
  } floor;

  // Drop ceilings: tile condition, light fixtures and services in the grid.
  struct Ceiling {
    double stained_fraction = 0.04;          // tiles with a water stain, [0, 1] (our estimate)
    double sagging_fraction = 0.03;          // tiles bowed or unseated, [0, 1] (our estimate)
    double replaced_fraction = 0.05;         // tiles replaced by a newer, whiter pattern, [0, 1]
    double sag = 0.012;                      // m, [0, 0.05]; how far a sagging tile drops at most
    double access_fraction = 0.015;          // tiles swapped for a hinged steel access panel, [0, 1]
    double troffer_2x2_fraction = 0.25;      // lights that are 2 x 2 ft instead of 2 x 4 ft troffers
                                             // laid across the corridor, [0, 1] (our estimate)
    double lights_off_fraction = 0.1;        // troffers switched off or failed: not emissive, no
                                             // light, [0, 1] (our estimate; energy codes encourage
                                             // delamping corridors)
    double parabolic_fraction = 0.4;         // troffers with parabolic louvres instead of a prismatic
                                             // lens, [0, 1] (our estimate)
    double sprinkler_spacing = 3.66;         // m, [1.83, 4.57]: NFPA 13 light hazard (offices,
                                             // schools): 15 ft max, 6 ft min between pendent
                                             // sprinklers, 225 ft2 each; 12 ft is a typical layout
    double smoke_detector_spacing = 9.14;    // m, [1, 30]: NFPA 72 17.7.3.2.3.1 nominal 30 ft, the
                                             // first within half of it from the end walls
    double speaker_spacing = 7.6;            // m, [1, 50]: paging speakers every 25 ft (our estimate
                                             // of corridor practice)
    double supply_spacing = 7.3;             // m, [1, 50]: one 2 x 2 ft supply diffuser per 24 ft
                                             // (our estimate; corridors need only 0.06 cfm/ft2 of
                                             // outdoor air, ASHRAE 62.1 Table 6.2.2.1)
    double return_spacing = 14.6;            // m, [1, 100]: one return grille per 48 ft (our estimate)
    void Visit(common::OptionsVisitor& v);
    std::string Validate() const;
  } ceiling;

  // Wall fixtures.
  struct Fixtures {
    enum class Handrails { kNone, kLeft, kRight, kBoth };
    double switch_fraction = 0.35;           // doors with a light switch on the corridor side, on
                                             // the latch side 6 in from the frame, [0, 1] (our estimate)
    double switch_height = 1.16;             // m, centre, [0.38, 1.22]: 48 in to the top of the plate,
                                             // the ADA 2010 308.2 reach limit (15-48 in)
    double card_reader_fraction = 0.2;       // doors with an access-card reader, [0, 1] (our estimate)
    double outlet_spacing = 3.66;            // m, [0.5, 100]: NEC 210.52(A) 6 ft rule (no point on a
                                             // wall more than 6 ft from a receptacle), i.e. 12 ft apart
    double outlet_height = 0.46;             // m, centre, [0.38, 1.22]: 18 in, above ADA's 15 in
    double pull_station_height = 1.17;       // m, centre, [1.07, 1.22]: NFPA 72 17.14.8 operable part
                                             // 42-48 in, within 5 ft of each exit (the corridor's open
                                             // ends and exit signs), 200 ft travel at most
    double strobe_spacing = 30.5;            // m, [3, 30.5]: NFPA 72 18.5.5 corridors: visible
                                             // appliances within 15 ft of each end, 100 ft apart
    double strobe_height = 2.2;              // m, lens centre, [2.03, 2.44]: 80-96 in (NFPA 72 18.5.5)
    double thermostat_spacing = 18.0;        // m, [1, 100]: one per HVAC zone (our estimate)
    double thermostat_height = 1.2;          // m, centre, [0.38, 1.22]: ADA 308.2 (48 in)
    double panel_spacing = 25.0;             // m, [1, 500]: flush electrical panelboards (our
                                             // estimate); top at 1.98 m (NEC 240.24(A): breaker
                                             // handles at most 6 ft 7 in)
    double access_panel_spacing = 15.0;      // m, [1, 500]: 12 x 12 in flush wall access doors for
                                             // valves (our estimate)
    double cabinet_spacing = 30.0;           // m, [1, 500]: surface-mounted AED / first-aid
                                             // cabinets, 16 x 22 in, 4 in deep (the most ADA 2010
                                             // 307.2 lets an object 27-80 in up protrude), handle
                                             // at the centre, 47 in up (308.2); spacing our estimate
    Handrails handrails = Handrails::kNone;  // none, left, right, both (hospitals, care homes)
    double handrail_height = 0.91;           // m, top of the rail, [0.865, 0.965]: ADA 505.4 34-38 in;
                                             // 1.5 in rail (505.7), 1.5 in from the wall (505.5)
    void Visit(common::OptionsVisitor& v);
    std::string Validate() const;
  } fixtures;

  // Door hardware and the rooms seen through doors.
  struct Doors {
    double kick_plate_fraction = 0.6;        // doors with a stainless kick plate on the push
                                             // (corridor) side, [0, 1] (our estimate)
    double kick_plate_height = 0.254;        // m, [0.1, 0.6]: 10 in, the common BHMA A156.6 size;
                                             // 2 in narrower than the leaf
    double vision_fraction = 0.35;           // doors with a vision lite, [0, 1] (our estimate)
    std::vector<double> vision_size = {0.127, 0.76};  // [w, h] m: a 5 x 30 in narrow lite
    double vision_sill = 1.09;               // m, [0.5, 1.5]: bottom of the glass at 43 in
                                             // (ADA 2010 404.2.11)
    double lit_room_fraction = 0.5;          // rooms behind doors with their lights on, [0, 1]
    double closer_fraction = 0.7;            // doors with a parallel-arm closer on the corridor side,
                                             // [0, 1] (our estimate)
    void Visit(common::OptionsVisitor& v);
    std::string Validate() const;
  } doors;

  void Visit(common::OptionsVisitor& v);
  std::string Validate() const;
};

const std::vector<const char*>& HandrailsNames();  // none, left, right, both

}  // namespace sim
