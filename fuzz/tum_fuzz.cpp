// libFuzzer harness: the TUM RGB-D readers (common/tum.h, issue 19) on arbitrary bytes, read as
// a list (rgb.txt) and as a trajectory (groundtruth.txt), then the trajectory interpolated at
// its own timestamps and between them. Only common::InputError may leave the readers; an
// interpolated pose is finite with a unit quaternion.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>

#include "common/errors.h"
#include "common/tum.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = (fuzz::ScratchDir("tum") / "input.txt").string();
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  try {
    (void)common::tum::ReadList(path);
  } catch (const common::InputError&) {
  }
  try {
    const auto trajectory = common::tum::ReadTrajectory(path);
    for (size_t i = 0; i < trajectory.size() && i < 64; ++i) {
      for (const double t : {trajectory[i].timestamp, trajectory[i].timestamp + 0.001}) {
        common::tum::Pose p;
        if (!common::tum::Interpolate(trajectory, t, 1.0, &p)) continue;
        double n = 0;
        for (double c : p.q) n += c * c;
        if (!std::isfinite(p.t[0] + p.t[1] + p.t[2]) || std::fabs(std::sqrt(n) - 1) > 1e-6) std::abort();
        (void)common::tum::OpticalHeading(p);
      }
    }
  } catch (const common::InputError&) {
  }
  return 0;
}
