// Small file helpers: read a whole file, write one atomically (temp name + rename), so a
// killed run never leaves a half file that looks whole.
#pragma once

#include <string>

namespace splintr {

// Throws InputError naming the path when it cannot be read.
std::string ReadFile(const std::string& path);
// Writes `bytes` to `path` via `path.tmp.<pid>` and rename(2). Throws InputError on failure.
void WriteFileAtomic(const std::string& path, const std::string& bytes);

}  // namespace splintr
