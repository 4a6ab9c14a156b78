// Output directories of a run: checked to be a directory the user could mean, and locked for
// the run so a second run into the same directory fails at once instead of sharing (or
// deleting) the first one's files.
#pragma once

#include <string>

namespace common {

// Throws InputError naming `option` (e.g. "--out") and `dir` when `dir` is empty, is the
// file-system root "/", or exists and is not a directory (a symlink to a directory is a
// directory). Nothing is created.
void CheckOutputDir(const std::string& dir, const std::string& option = "--out");

// An exclusive flock(2) on DIR/.lock, held from construction until destruction (or process
// exit: the kernel releases it even after kill -9). The constructor runs CheckOutputDir,
// creates DIR (and parents) if needed and writes its pid into the lock file; when another
// process holds the lock it throws InputError at once ("DIR: locked by pid N: another run
// writes into this directory"), without waiting. The destructor removes DIR/.lock; after a
// kill -9 a stale file stays, which is harmless: flock, not the file's existence, is the lock.
class OutputDirLock {
 public:
  explicit OutputDirLock(const std::string& dir, const std::string& option = "--out");
  ~OutputDirLock();
  OutputDirLock(const OutputDirLock&) = delete;
  OutputDirLock& operator=(const OutputDirLock&) = delete;

  const std::string& path() const { return path_; }  // DIR/.lock

 private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace common
