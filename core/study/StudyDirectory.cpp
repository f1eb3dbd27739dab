#include "core/study/StudyDirectory.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <system_error>

#include <nlohmann/json.hpp>

#include "core/model/AtomicFile.h"
#include "core/model/Diagnostic.h"

namespace tmsarch {
namespace {

namespace fs = std::filesystem;

constexpr const char* kMarkerFile = "run.json";

// A probe this large must fit before any computing starts: a disk that
// cannot take it cannot take the results either.
constexpr std::size_t kProbeBytes = 64 * 1024;

[[noreturn]] void fail(const std::string& folder, const std::string& message, const std::string& fix) {
  throw InputError(Diagnostic{folder, "", message, fix});
}

// The folder as an absolute path without a trailing separator, so that
// "out/", "./out" and "out" name one lock and one staging sibling.
fs::path normalTarget(const std::string& folder) {
  fs::path p = fs::absolute(fs::path(folder)).lexically_normal();
  if (!p.has_filename()) p = p.parent_path();
  return p;
}

// What an earlier study or enumeration left (with or without the marker of
// this version): such a folder may be replaced whole.
bool looksLikeStudy(const fs::path& dir) {
  std::error_code ec;
  return fs::exists(dir / "run.json", ec) || fs::exists(dir / "results.json", ec) ||
         fs::exists(dir / "summary.json", ec);
}

bool isEmptyFolder(const fs::path& dir) {
  std::error_code ec;
  return fs::is_empty(dir, ec) && !ec;
}

// What dead runs left beside the target: staging folders never renamed and
// old folders never removed. Only called while holding the lock.
void removeLeftovers(const fs::path& target) {
  const std::string tmpPrefix = hiddenSiblingName(target.filename().string(), ".tmp-");
  const std::string oldPrefix = hiddenSiblingName(target.filename().string(), ".old-");
  std::error_code ec;
  for (fs::directory_iterator it(target.parent_path(), ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(tmpPrefix, 0) == 0 || name.rfind(oldPrefix, 0) == 0) {
      std::error_code ignored;
      fs::remove_all(it->path(), ignored);
    }
  }
}

std::string makeSibling(const fs::path& target, const char* kind) {
  std::string pattern =
      (target.parent_path() / (hiddenSiblingName(target.filename().string(), kind) + "XXXXXX")).string();
  if (::mkdtemp(pattern.data()) == nullptr) {
    const int e = errno;
    fail(target.string(), "cannot create a folder in " + target.parent_path().string() + ": " + systemReason(e),
         "choose an output folder in a place you can write to");
  }
  // mkdtemp makes it private (0700); the result is an ordinary folder.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  ::chmod(pattern.c_str(), 0777 & ~mask);
  return pattern;
}

void probeWritable(const std::string& target, const std::string& staging) {
  const std::string probe = staging + "/.write-probe";
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
  if (fd < 0) {
    const int e = errno;
    fail(target, "cannot write in the output folder: " + systemReason(e),
         "choose a folder you can write to, or change its permissions");
  }
  const std::string block(kProbeBytes, '\0');
  ssize_t written = ::write(fd, block.data(), block.size());
  int e = written < 0 ? errno : (static_cast<std::size_t>(written) < block.size() ? ENOSPC : 0);
  if (::close(fd) != 0 && e == 0) e = errno;
  ::unlink(probe.c_str());
  if (e != 0)
    fail(target, "cannot write in the output folder: " + systemReason(e),
         "free space on the disk, or choose another folder");
}

}  // namespace

StudyDirectory::StudyDirectory(const std::string& folder) {
  const fs::path target = normalTarget(folder);
  target_ = target.string();
  if (target.filename().empty() || target.parent_path() == target)
    fail(folder, "cannot be an output folder (it is the root)", "give a folder of its own, e.g. --out study");
  std::error_code ec;
  const fs::file_status status = fs::status(target, ec);
  if (fs::exists(status) && !fs::is_directory(status))
    fail(folder, "is a file, not a folder", "choose another --out, or remove the file");
  fs::create_directories(target.parent_path(), ec);
  if (ec)
    fail(folder, "cannot create the folder " + target.parent_path().string() + ": " + systemReason(ec.value()),
         "choose an output folder in a place you can write to");
  lock_ = std::make_unique<DirectoryLock>(target_);
  if (fs::is_directory(status)) {
    if (!isEmptyFolder(target) && !looksLikeStudy(target))
      fail(folder, "is a folder with other files, not an earlier study's output (it would be replaced whole)",
           "choose a new or empty folder for --out");
    // Moving a folder rewrites its ".." entry: it must be writable itself.
    if (::access(target_.c_str(), W_OK) != 0) {
      const int e = errno;
      fail(folder, "the earlier study's folder cannot be replaced: " + systemReason(e),
           "make it writable, or choose another --out");
    }
  }
  removeLeftovers(target);
  staging_ = makeSibling(target, ".tmp-");
  try {
    probeWritable(target_, staging_);
  } catch (...) {
    discard();
    throw;
  }
}

StudyDirectory::StudyDirectory(const std::string& folder, const Resume& resume) {
  const fs::path target = normalTarget(folder);
  target_ = target.string();
  if (target.filename().empty() || target.parent_path() == target)
    fail(folder, "cannot be an output folder (it is the root)", "give the folder of the interrupted run");
  lock_ = std::make_unique<DirectoryLock>(target_);
  const std::string tmpPrefix = hiddenSiblingName(target.filename().string(), ".tmp-");
  fs::file_time_type newest{};
  std::error_code ec;
  for (fs::directory_iterator it(target.parent_path(), ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    std::error_code ignored;
    if (name.rfind(tmpPrefix, 0) != 0 || !fs::exists(it->path() / resume.marker, ignored)) continue;
    const auto time = fs::last_write_time(it->path() / resume.marker, ignored);
    if (staging_.empty() || time > newest) {
      staging_ = it->path().string();
      newest = time;
    }
  }
  if (staging_.empty())
    fail(folder,
         isComplete(target_) ? "holds a finished study; there is nothing to resume"
                             : "has no interrupted run to resume (none left its staging folder beside it)",
         "start a new run with --out " + folder);
}

StudyDirectory::~StudyDirectory() {
  if (!committed_) discard();
}

void StudyDirectory::discard() {
  if (staging_.empty() || committed_) return;
  std::error_code ignored;
  fs::remove_all(staging_, ignored);
  staging_.clear();
}

void StudyDirectory::commit() {
  const fs::path staging(staging_);
  // The marker is written last, into the staging folder: a folder that has
  // it has every other file.
  nlohmann::json run = nlohmann::json::object();
  std::error_code ec;
  if (fs::exists(staging / kMarkerFile, ec)) {
    try {
      run = nlohmann::json::parse(readFile((staging / kMarkerFile).string(), "run file"));
    } catch (const nlohmann::json::exception&) {
      run = nlohmann::json::object();
    }
  }
  run["complete"] = true;
  writeFileAtomically((staging / kMarkerFile).string(), run.dump(2) + "\n");
  // Everything is on the disk before the folder moves into place, so that a
  // crash leaves the earlier study or this one: writeFileAtomically flushed
  // each file and its folder's entries (the marker last, with the staging
  // folder's), and files written otherwise (the PDF) are flushed by their
  // writer with syncFile.

  if (!fs::exists(target_, ec)) {
    if (std::rename(staging_.c_str(), target_.c_str()) != 0) {
      const int e = errno;
      fail(target_, "cannot move the finished study into place: " + systemReason(e),
           "check the folder's permissions and run again");
    }
  } else if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) != 0) {
    // Without an atomic exchange (some file systems): move the old folder
    // aside, the new one in, then remove the old one.
    const int exchangeError = errno;
    if (exchangeError != EINVAL && exchangeError != ENOSYS && exchangeError != ENOTSUP)
      fail(target_, "cannot replace the earlier study's folder: " + systemReason(exchangeError),
           "check the folder's permissions and run again");
    const std::string old = makeSibling(target_, ".old-");
    ::rmdir(old.c_str());
    if (std::rename(target_.c_str(), old.c_str()) != 0) {
      const int e = errno;
      fail(target_, "cannot move the earlier study's folder aside: " + systemReason(e),
           "check the folder's permissions and run again");
    }
    if (std::rename(staging_.c_str(), target_.c_str()) != 0) {
      const int e = errno;
      std::rename(old.c_str(), target_.c_str());
      fail(target_, "cannot move the finished study into place: " + systemReason(e),
           "check the folder's permissions and run again");
    }
    staging_ = old;
  }
  // After an exchange the staging path holds the earlier folder.
  committed_ = true;
  std::error_code ignored;
  if (fs::exists(staging_, ignored)) fs::remove_all(staging_, ignored);
  staging_.clear();
  // The rename reaches the disk with the parent folder's entries.
  syncFolder(fs::path(target_).parent_path().string());
}

bool StudyDirectory::isComplete(const std::string& folder) {
  try {
    const auto run = nlohmann::json::parse(readFile((fs::path(folder) / kMarkerFile).string(), "run file"));
    return run.is_object() && run.value("complete", false) == true;
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace tmsarch
