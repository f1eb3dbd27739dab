#include "core/model/AtomicFile.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "core/model/Diagnostic.h"

namespace tmsarch {
namespace {

const char* errnoName(int e) {
  switch (e) {
    case ENOSPC: return "ENOSPC";
    case EDQUOT: return "EDQUOT";
    case EACCES: return "EACCES";
    case EPERM: return "EPERM";
    case EROFS: return "EROFS";
    case ENOENT: return "ENOENT";
    case ENOTDIR: return "ENOTDIR";
    case EISDIR: return "EISDIR";
    case EIO: return "EIO";
    case EEXIST: return "EEXIST";
    case ENOTEMPTY: return "ENOTEMPTY";
    case EXDEV: return "EXDEV";
    case EFBIG: return "EFBIG";
    case ENAMETOOLONG: return "ENAMETOOLONG";
    default: return nullptr;
  }
}

std::string fixFor(int e) {
  if (e == ENOSPC || e == EDQUOT) return "free space on the disk, or choose another folder";
  if (e == EACCES || e == EPERM || e == EROFS) return "choose a folder you can write to, or change its permissions";
  if (e == EIO) return "the disk reported an error: check it, or choose a folder on another disk";
  return "check the folder exists and is writable";
}

[[noreturn]] void writeFailed(const std::string& path, const char* what, int e) {
  throw InputError(Diagnostic{path, "", std::string(what) + ": " + systemReason(e), fixFor(e)});
}

// write(2) may write less than asked; EINTR (a signal such as Ctrl-C being
// handled) is not a failure.
bool writeAll(int fd, std::string_view data) {
  while (!data.empty()) {
    const ssize_t n = ::write(fd, data.data(), data.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    data.remove_prefix(static_cast<std::size_t>(n));
  }
  return true;
}

std::atomic<int> injectedSyncError{0};

// fsync(2), or the injected failure. EINTR is retried; EINVAL means the file
// system does not sync this kind of file (a pipe, some virtual file
// systems), which is no failure of the data.
int syncDescriptor(int fd) {
  if (const int injected = injectedSyncError.load()) return injected;
  while (::fsync(fd) != 0) {
    if (errno == EINTR) continue;
    return errno == EINVAL ? 0 : errno;
  }
  return 0;
}

std::string parentFolder(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

std::string withArticle(const std::string& noun) {
  const bool vowel = !noun.empty() && std::string("aeiou").find(noun[0]) != std::string::npos;
  return (vowel ? "an " : "a ") + noun;
}

}  // namespace

std::string systemReason(int e) {
  std::string text = std::strerror(e);
  if (const char* name = errnoName(e)) text += std::string(" (") + name + ")";
  return text;
}

namespace {

// Writes `contents` to the temporary file beside `path`, flushed to the disk
// when `sync` is set, and renames it over `path`.
void replaceFile(const std::string& path, std::string_view contents, bool sync) {
  const std::string tmp = path + ".tmp-save";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) writeFailed(path, "cannot write the file", errno);
  if (!writeAll(fd, contents)) {
    const int e = errno;
    ::close(fd);
    ::unlink(tmp.c_str());
    writeFailed(path, "writing the file failed", e);
  }
  // On the disk before it replaces the old file: a rename that reaches the
  // disk before the data would leave an empty file after a crash.
  if (const int e = sync ? syncDescriptor(fd) : 0) {
    ::close(fd);
    ::unlink(tmp.c_str());
    writeFailed(path, "flushing the file to the disk failed", e);
  }
  // close() reports delayed write errors (quota, network file systems).
  if (::close(fd) != 0 && errno != EINTR) {
    const int e = errno;
    ::unlink(tmp.c_str());
    writeFailed(path, "writing the file failed", e);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int e = errno;
    ::unlink(tmp.c_str());
    writeFailed(path, "cannot replace the file", e);
  }
}

}  // namespace

void writeFileAtomically(const std::string& path, std::string_view contents) {
  replaceFile(path, contents, true);
  syncFolder(parentFolder(path));
}

void writeFileDeferringSync(const std::string& path, std::string_view contents) {
  replaceFile(path, contents, false);
}

namespace {

// syncfs(2) of the file system holding fd, or the injected failure; EINTR is
// retried.
int syncFileSystemOf(int fd) {
  if (const int injected = injectedSyncError.load()) return injected;
  while (::syncfs(fd) != 0)
    if (errno != EINTR) return errno;
  return 0;
}

// Opens `path` with `flags`, flushes it with `flush` (0 or an errno) and
// closes it; a failure to open or to flush throws the message given for it
// with the system's reason.
void flushPath(const std::string& path, int flags, int (*flush)(int fd), const char* cannotOpen,
               const char* flushFailed) {
  const int fd = ::open(path.c_str(), flags | O_CLOEXEC);
  if (fd < 0) {
    const int e = errno;
    throw InputError(Diagnostic{path, "", std::string(cannotOpen) + ": " + systemReason(e), fixFor(e)});
  }
  const int e = flush(fd);
  ::close(fd);
  if (e != 0) throw InputError(Diagnostic{path, "", std::string(flushFailed) + ": " + systemReason(e), fixFor(e)});
}

}  // namespace

void syncFileSystem(const std::string& folder) {
  flushPath(folder, O_RDONLY | O_DIRECTORY, syncFileSystemOf, "cannot open the folder to flush its files to the disk",
            "flushing the folder's files to the disk failed");
}

void syncFolder(const std::string& folder) {
  flushPath(folder, O_RDONLY | O_DIRECTORY, syncDescriptor, "cannot open the folder to flush it to the disk",
            "flushing the folder to the disk failed");
}

void syncFile(const std::string& path) {
  flushPath(path, O_RDONLY, syncDescriptor, "cannot open the file to flush it to the disk",
            "flushing the file to the disk failed");
}

void failSyncsForTest(int errorNumber) {
  injectedSyncError.store(errorNumber);
}

std::string readFile(const std::string& path, const char* what, std::uintmax_t maxBytes) {
  const std::string kind(what);
  // Open first and inspect what was opened, so the checks hold for the file
  // read. O_NONBLOCK keeps a FIFO without a writer from blocking the open.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) {
    const int e = errno;
    if (e == ENOENT)
      throw InputError(Diagnostic{path, "", "the " + kind + " does not exist", "check the path and the spelling"});
    throw InputError(Diagnostic{path, "", "cannot open the " + kind + ": " + systemReason(e),
                                "check the path and the file's permissions"});
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const int e = errno;
    ::close(fd);
    throw InputError(Diagnostic{path, "", "cannot read the " + kind + ": " + systemReason(e), "check the file"});
  }
  if (S_ISDIR(st.st_mode)) {
    ::close(fd);
    throw InputError(Diagnostic{path, "", "is a folder, not " + withArticle(kind), "give the path of the file"});
  }
  if (!S_ISREG(st.st_mode)) {
    ::close(fd);
    throw InputError(Diagnostic{path, "", "is not a regular file (a device, a pipe or a socket)",
                                "give the path of the saved " + kind});
  }
  if (static_cast<std::uintmax_t>(st.st_size) > maxBytes) {
    ::close(fd);
    throw InputError(Diagnostic{path, "",
                                "the file is " + std::to_string(st.st_size) + " bytes, more than the " +
                                    std::to_string(maxBytes >> 20) + " MiB limit for " + kind + "s",
                                "give the right file; " + withArticle(kind) + " is far smaller"});
  }
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  std::string text;
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n == 0) break;
    if (n < 0) {
      if (errno == EINTR) continue;
      const int e = errno;
      ::close(fd);
      throw InputError(Diagnostic{path, "", "cannot read the " + kind + ": " + systemReason(e),
                                  "check the disk and the file's permissions"});
    }
    text.append(buffer, static_cast<std::size_t>(n));
    // A file that grows while it is read is held to the same limit.
    if (text.size() > maxBytes) {
      ::close(fd);
      throw InputError(Diagnostic{
          path, "",
          "the file grew past the " + std::to_string(maxBytes >> 20) + " MiB limit for " + kind + "s while it was read",
          "give a file that is not being written"});
    }
  }
  ::close(fd);
  return text;
}

}  // namespace tmsarch
