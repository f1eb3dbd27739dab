#include "core/study/DirectoryLock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <ctime>
#include <filesystem>

#include "core/model/AtomicFile.h"
#include "core/model/Diagnostic.h"

namespace tmsarch {
namespace {

std::string holderText() {
  char host[256] = "unknown host";
  ::gethostname(host, sizeof host - 1);
  const std::time_t now = std::time(nullptr);
  char started[64];
  std::strftime(started, sizeof started, "%Y-%m-%d %H:%M:%S UTC", std::gmtime(&now));
  return "pid " + std::to_string(::getpid()) + " on " + host + ", started " + started;
}

std::string readHolder(int fd) {
  char buffer[512];
  const ssize_t n = ::pread(fd, buffer, sizeof buffer - 1, 0);
  if (n <= 0) return "a process that has not recorded itself yet";
  std::string text(buffer, static_cast<std::size_t>(n));
  while (!text.empty() && (text.back() == '\n' || text.back() == '\0')) text.pop_back();
  return text;
}

}  // namespace

std::string hiddenSiblingName(const std::string& folderName, const char* suffix) {
  // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "." + s.
  std::string name(1, '.');
  name += folderName;
  name += suffix;
  return name;
}

DirectoryLock::DirectoryLock(const std::string& folder) {
  namespace fs = std::filesystem;
  const fs::path target(folder);
  lockPath_ = (target.parent_path() / hiddenSiblingName(target.filename().string(), ".lock")).string();
  // A holder unlinks the lock file before releasing it, so the file opened
  // here may be one that was just removed: lock, then check that the path
  // still names the locked file, else try again.
  for (int attempt = 0; attempt < 100; ++attempt) {
    const int fd = ::open(lockPath_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) {
      const int e = errno;
      throw InputError(Diagnostic{folder, "", "cannot create the lock file " + lockPath_ + ": " + systemReason(e),
                                  "choose an output folder in a place you can write to"});
    }
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int e = errno;
      std::string holder = e == EWOULDBLOCK ? readHolder(fd) : std::string();
      ::close(fd);
      if (e == EWOULDBLOCK)
        throw InputError(Diagnostic{folder, "", "another run is writing this folder (" + holder + ")",
                                    "wait for it to finish, or choose another --out"});
      throw InputError(Diagnostic{folder, "", "cannot lock " + lockPath_ + ": " + systemReason(e),
                                  "choose an output folder on a local disk"});
    }
    struct stat opened {
    }, named{};
    if (::fstat(fd, &opened) == 0 && ::stat(lockPath_.c_str(), &named) == 0 && opened.st_ino == named.st_ino &&
        opened.st_dev == named.st_dev) {
      fd_ = fd;
      break;
    }
    ::close(fd);
  }
  if (fd_ < 0)
    throw InputError(Diagnostic{folder, "", "cannot take the lock " + lockPath_ + ": it keeps being replaced",
                                "make sure one run at a time writes this folder"});
  const std::string holder = holderText() + "\n";
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, holder.data(), holder.size(), 0) < 0) {
    // The lock holds without the note; a second run then says less.
  }
}

DirectoryLock::~DirectoryLock() {
  if (fd_ < 0) return;
  ::unlink(lockPath_.c_str());  // while still locked: see the constructor
  ::close(fd_);
}

}  // namespace tmsarch
