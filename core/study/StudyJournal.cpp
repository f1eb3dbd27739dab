#include "core/study/StudyJournal.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <exception>
#include <filesystem>
#include <limits>

#include "core/model/AtomicFile.h"
#include "core/model/Diagnostic.h"

namespace tmsarch {
namespace {

constexpr char kMagic[4] = {'T', 'M', 'J', '1'};
constexpr std::size_t kHeader = sizeof kMagic + sizeof(std::uint64_t);
constexpr std::size_t kTrailer = sizeof(std::uint64_t);

std::uint64_t load64(const char* p) {
  std::uint64_t v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

[[noreturn]] void fail(const std::string& path, const std::string& what, int error) {
  throw InputError(Diagnostic{path, "", what + ": " + systemReason(error),
                              "check the disk and the folder's permissions, or start a new run with --out"});
}

}  // namespace

std::uint64_t StudyJournal::checksum(std::string_view bytes) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

StudyJournal::Contents StudyJournal::read(const std::string& path) {
  Contents contents;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return contents;
  // No size limit beyond the disk's: a journal holds every time series.
  const std::string bytes = readFile(path, "study journal", std::numeric_limits<std::uintmax_t>::max());
  std::size_t at = 0;
  while (bytes.size() - at >= kHeader + kTrailer) {
    if (std::memcmp(bytes.data() + at, kMagic, sizeof kMagic) != 0) break;
    const std::uint64_t length = load64(bytes.data() + at + sizeof kMagic);
    if (length > bytes.size() - at - kHeader - kTrailer) break;  // cut short
    const std::string_view payload(bytes.data() + at + kHeader, length);
    if (load64(bytes.data() + at + kHeader + length) != checksum(payload)) break;
    try {
      contents.records.push_back(decodeArchitectureRuns(payload));
    } catch (const std::exception&) {
      break;
    }
    at += kHeader + length + kTrailer;
  }
  contents.validBytes = at;
  return contents;
}

StudyJournal::StudyJournal(const std::string& path, std::uint64_t keepBytes) : path_(path) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) fail(path, "cannot open the study journal", errno);
  if (::ftruncate(fd_, static_cast<off_t>(keepBytes)) != 0 ||
      ::lseek(fd_, static_cast<off_t>(keepBytes), SEEK_SET) < 0) {
    const int e = errno;
    ::close(fd_);
    fail(path, "cannot prepare the study journal", e);
  }
}

StudyJournal::~StudyJournal() {
  if (fd_ >= 0) ::close(fd_);
}

void StudyJournal::append(const std::string& archId, const std::vector<ScenarioResult>& runs) {
  const std::string payload = encodeArchitectureRuns(archId, runs);
  std::string record(kMagic, sizeof kMagic);
  const std::uint64_t length = payload.size();
  record.append(reinterpret_cast<const char*>(&length), sizeof length);
  record += payload;
  const std::uint64_t sum = checksum(payload);
  record.append(reinterpret_cast<const char*>(&sum), sizeof sum);
  // One write per record, repeated only for a short write: the kernel has
  // the record once write returns, so a killed process loses nothing here.
  for (std::size_t done = 0; done < record.size();) {
    const ssize_t n = ::write(fd_, record.data() + done, record.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail(path_, "cannot append to the study journal", errno);
    }
    done += static_cast<std::size_t>(n);
  }
}

std::string StudyJournal::sampleRecordId(const std::string& archId, int sample) {
  return archId + "@sample-" + std::to_string(sample);
}

std::optional<StudyJournal::SampleRecord> StudyJournal::parseSampleRecordId(std::string_view id) {
  constexpr std::string_view kMark = "@sample-";
  const std::size_t at = id.find(kMark);
  if (at == std::string_view::npos || at == 0) return std::nullopt;
  const std::string_view digits = id.substr(at + kMark.size());
  if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string_view::npos)
    return std::nullopt;
  return SampleRecord{std::string(id.substr(0, at)), std::stoi(std::string(digits))};
}

}  // namespace tmsarch

namespace tmsarch {

std::string StudyJournal::tuningRecordId(const std::string& archId) {
  return archId + "@tuning";
}

std::optional<std::string> StudyJournal::parseTuningRecordId(std::string_view id) {
  constexpr std::string_view kMark = "@tuning";
  if (id.size() <= kMark.size() || id.substr(id.size() - kMark.size()) != kMark) return std::nullopt;
  const std::string_view arch = id.substr(0, id.size() - kMark.size());
  if (arch.find('@') != std::string_view::npos) return std::nullopt;
  return std::string(arch);
}

}  // namespace tmsarch
