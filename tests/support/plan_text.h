// Editing a test's plan text: `text` with `from` (which must occur) replaced by `to`.
#pragma once

#include <string>

#include <catch2/catch.hpp>

namespace splintr::testing {

inline std::string ReplaceOnce(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

}  // namespace splintr::testing
