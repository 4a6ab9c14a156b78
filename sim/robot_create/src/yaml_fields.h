// Internal helpers: range checks for Validate() and flat YAML maps of numbers -> struct fields.
#pragma once

#include <initializer_list>
#include <vector>
#include <sstream>
#include <string>

namespace YAML { class Node; }

namespace sim::internal {

// Appends "name = value is outside [lo, hi]" to `msg` (separated by "; ") when out of range.
inline void CheckRange(std::string* msg, const char* name, double value, double lo, double hi) {
  if (value >= lo && value <= hi) return;  // also rejects NaN
  std::ostringstream s;
  if (!msg->empty()) s << "; ";
  s << name << " = " << value << " is outside [" << lo << ", " << hi << "]";
  *msg += s.str();
}

// Appends a free-form problem to `msg`.
inline void AddProblem(std::string* msg, const std::string& problem) {
  if (!msg->empty()) *msg += "; ";
  *msg += problem;
}

// One numeric (or boolean, stored as 0/1) field of a struct, addressed by its YAML key.
struct Field {
  const char* key;
  double* value;
};

// Reads the map `node` into `fields`. Throws std::runtime_error
// "<context>:<line>: <key>: ..." on a non-map node, an unknown key or a non-number.
void LoadFields(const YAML::Node& node, const std::string& context,
                const std::vector<Field>& fields);

// Shortest decimal text that reads back as exactly `v` (std::to_chars).
std::string Shortest(double v);

// The fields as a flat YAML map (the inverse of LoadFields; exact round trip).
YAML::Node SaveFields(const std::vector<Field>& fields);

}  // namespace sim::internal
