// Generated buildings (issue 16): a floor plan, in the same YAML users write by hand
// (sim/world/build.h), drawn from a seed and a style. The layout is a ring of corridors around
// a grid of room blocks, cross corridors through the grid (loops and junctions), dead-end
// spurs out of the ring (stairs, with exit signs) and, on some floors, an elevator lobby. Each
// corridor is either distinctive (painted, varied doors with name plates, posters, flyer
// boards, furniture) or repetitive (cinder block, identical doors that differ only in their
// numbers, almost nothing else): `repetitiveness` is the share of repetitive ones. The plan
// has `dressing:` on (drop ceilings, fixtures, door hardware, wear). Same options, same bytes.
#pragma once

#include <string>
#include <vector>

#include "common/options.h"

namespace sim {

struct GenerateOptions {
  enum class Style { kOffice, kSchool, kLab, kHospital };
  enum class Size { kSmall, kMedium, kLarge };
  static const std::vector<const char*>& StyleNames();  // office, school, lab, hospital
  static const std::vector<const char*>& SizeNames();   // small, medium, large
  int seed = 1;                     // every draw, [0, 2147483647]
  Style style = Style::kOffice;     // corridor widths, door spacing, numbering, finishes (below)
  Size size = Size::kSmall;         // room blocks: small 2 x 1 (one loop), medium 2 x 2 or 3 x 1,
                                    // large 3 x 2; 14-22 m x 9-14 m each (seeded)
  double repetitiveness = 0.5;      // share of repetitive corridors, [0, 1]
  int spurs = -1;                   // dead-end spurs (stairs) out of the ring, [0, 4]; -1 = 1-2
                                    // (seeded)
  int lobby = -1;                   // an elevator lobby: 1 yes, 0 no, -1 = by the style's share
  std::string name;                 // the world's name; "" = gen_<style>_<seed>
  void Visit(common::OptionsVisitor& v);
  std::string Validate() const;
};

// The plan YAML of a generated building. Deterministic: the same options give the same text.
std::string GeneratePlanYaml(const GenerateOptions& options);

}  // namespace sim
