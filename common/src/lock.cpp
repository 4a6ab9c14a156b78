#include "common/lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "common/errors.h"

namespace fs = std::filesystem;

namespace common {

void CheckOutputDir(const std::string& dir, const std::string& option) {
  if (dir.empty()) throw InputError("<argument>", option, dir, "an output directory is required");
  std::error_code ec;
  const fs::path p(dir);
  // "/" however written ("//", "/.", "/tmp/..").
  const fs::path canonical = fs::weakly_canonical(p, ec);
  if (!ec && canonical == canonical.root_path()) {
    throw InputError("<argument>", option, dir, "refusing to write into the file-system root; give a directory");
  }
  const fs::file_status st = fs::status(p, ec);
  if (fs::exists(st) && !fs::is_directory(st)) {
    throw InputError("<argument>", option, dir, "exists and is not a directory");
  }
}

OutputDirLock::OutputDirLock(const std::string& dir, const std::string& option) {
  CheckOutputDir(dir, option);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw InputError("<argument>", option, dir, "cannot create the directory: " + ec.message());
  path_ = (fs::path(dir) / ".lock").string();
  // Open, lock, then check the locked file is still the one at DIR/.lock: a holder unlinks
  // it on release, and a lock won on an unlinked file would lock nothing.
  for (int attempt = 0; fd_ < 0; ++attempt) {
    const int fd = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) throw InputError(path_, "", "", std::string("cannot open the lock file: ") + std::strerror(errno));
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int err = errno;
      // The holder wrote its pid; read it for the message.
      char buf[32] = {};
      const ssize_t n = ::pread(fd, buf, sizeof(buf) - 1, 0);
      std::string holder = n > 0 ? std::string(buf, static_cast<size_t>(n)) : std::string("?");
      while (!holder.empty() && (holder.back() == '\n' || holder.back() == ' ')) holder.pop_back();
      ::close(fd);
      if (err == EWOULDBLOCK) {
        throw InputError("<argument>", option, dir,
                         "locked by pid " + holder + ": another run writes into this directory");
      }
      throw InputError(path_, "", "", std::string("cannot lock: ") + std::strerror(err));
    }
    struct stat held {}, named {};
    if (::fstat(fd, &held) == 0 && ::stat(path_.c_str(), &named) == 0 && held.st_dev == named.st_dev &&
        held.st_ino == named.st_ino) {
      fd_ = fd;
    } else {
      ::close(fd);  // released and unlinked under us: try the new file
      if (attempt > 100) throw InputError(path_, "", "", "cannot lock: the lock file keeps changing");
    }
  }
  // Ours now: record our pid (truncate first, the previous holder's may be longer). Without
  // it the lock still holds; a second run's message then shows "?".
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) == 0) (void)!::pwrite(fd_, pid.data(), pid.size(), 0);
}

OutputDirLock::~OutputDirLock() {
  // Unlink while still holding the lock (a waiting opener re-checks the inode), then release.
  if (fd_ >= 0) {
    ::unlink(path_.c_str());
    ::close(fd_);
  }
}

}  // namespace common
