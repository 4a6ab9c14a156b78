// The common::InputError a call throws; fails the test when it throws anything else or nothing
// (`what` names the input in the failure message).
#pragma once

#include <string>

#include <catch2/catch.hpp>

#include "common/errors.h"

namespace splintr::testing {

template <typename F>
common::InputError InputErrorOf(F&& call, const std::string& what) {
  try {
    call();
  } catch (const common::InputError& e) {
    return e;
  } catch (const std::exception& e) {
    FAIL("not an InputError: " << e.what());
  }
  FAIL("loaded: " << what);
  return common::InputError("", "", "", "");
}

}  // namespace splintr::testing
