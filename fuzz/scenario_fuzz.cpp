// libFuzzer: the scenario YAML loader (testbed/src/scenario.cpp: keys, start pose, events,
// the splintr section, profiles) on arbitrary text, read from a file as `splintr-sim run`
// reads it.
#include <cstdint>

#include "fuzz_support.h"
#include "testbed/scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto path = fuzz::ScratchDir("scenario") / "scenario.yaml";
  fuzz::WriteBytes(path, data, size);
  fuzz::CleanRejectionsOnly([&] { (void)testbed::LoadScenario(path.string()); });
  return 0;
}
