// The ridge registry: one line per ridge in registry.cpp. Internal to the core.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "splintr/ridge.h"

namespace YAML { class Node; }

namespace splintr::internal {

// Builds a ridge from its YAML section over its defaults. Sets *enabled from the section's
// `enabled` key and *expanded to the fully expanded YAML. Returns null when disabled.
using MakeRidgeFn = std::unique_ptr<Ridge> (*)(const YAML::Node& section, const std::string& file,
                                               const std::string& prefix, bool* enabled, std::string* expanded);

struct RidgeRegistration {
  const char* name;
  const char* doc;
  MakeRidgeFn make;
};

// In the thesis's fngReport order: key, obj, lines, colorhist, text.
const std::vector<RidgeRegistration>& RidgeRegistry();

}  // namespace splintr::internal
