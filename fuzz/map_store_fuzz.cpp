// libFuzzer harness: the map store's open + resume path on an arbitrary file. The bytes are
// written to a private temporary file, opened read-write as `--resume` does (the store's
// checks of format, version, node ids, edges, steps and the saved belief against the map),
// loaded, and the loaded belief's neighbourhood walked as the engine's next step would.
// Only common::InputError may leave the store.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "common/errors.h"
#include "splintr/config.h"
#include "splintr/slam/store.h"

namespace {

// In memory when the machine has /dev/shm (the store syncs every commit; a disk would make
// this a few runs a second).
std::string Scratch() {
  std::error_code ec;
  const std::filesystem::path base =
      std::filesystem::is_directory("/dev/shm", ec) ? std::filesystem::path("/dev/shm") : std::filesystem::temp_directory_path();
  const std::string dir = (base / ("splintr_fuzz_map_" + std::to_string(::getpid()))).string();
  std::filesystem::create_directories(dir);
  return dir + "/map.db";
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const splintr::Config config = splintr::Config::Defaults();
  static const std::string path = Scratch();
  for (const char* suffix : {"", "-wal", "-shm", "-journal"}) std::remove((path + suffix).c_str());
  if (size > 0) std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  try {
    splintr::slam::MapStore store(path, splintr::slam::MapStore::Mode::kReadWrite, config);
    const splintr::slam::SlamState state = store.Load();
    if (state.belief.current >= 0) (void)state.map.Neighbours(state.belief.current);
    for (int n : state.belief.look_ahead) (void)state.map.Neighbours(n);
    (void)store.EventLines();
    (void)store.StepCount();
  } catch (const common::InputError&) {
  }
  return 0;
}
