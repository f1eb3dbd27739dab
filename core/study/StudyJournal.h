#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/study/ScenarioResultCodec.h"

namespace tmsarch {

// The journal of a running study (docs/method.md#files): one record per
// architecture whose simulations finished, appended and written through to
// the file as it completes, so that a run killed at any point (kill -9)
// loses at most the architectures still running. A record is
// "TMJ1" | payload length (8 bytes) | payload | FNV-1a of the payload (8
// bytes); the payload is encodeArchitectureRuns. A record cut short by a
// kill, or one that does not check out, ends the journal: it and anything
// after it are ignored and cut off before new records are appended.
class StudyJournal {
 public:
  struct Contents {
    std::vector<DecodedArchitectureRuns> records;  // in the order they were written
    std::uint64_t validBytes = 0;                  // the length of the intact records
  };
  // A missing file is an empty journal. Throws InputError naming the file
  // when it exists but cannot be read.
  static Contents read(const std::string& path);

  // Opens `path` for appending after its first `keepBytes` bytes (what
  // read() found intact; 0 for a new journal). Throws InputError naming the
  // file and the system's reason.
  StudyJournal(const std::string& path, std::uint64_t keepBytes);
  ~StudyJournal();
  StudyJournal(const StudyJournal&) = delete;
  StudyJournal& operator=(const StudyJournal&) = delete;

  // Not thread-safe: the study stores one architecture at a time.
  void append(const std::string& archId, const std::vector<ScenarioResult>& runs);

  static std::uint64_t checksum(std::string_view bytes);

  // A robust-front record (docs/method.md#robust-front) carries the
  // objective runs of one architecture in one parameter sample under the id
  // "<architecture>@sample-<k>"; '@' never occurs in an architecture id.
  static std::string sampleRecordId(const std::string& archId, int sample);
  struct SampleRecord {
    std::string archId;
    int sample = 0;
  };
  static std::optional<SampleRecord> parseSampleRecordId(std::string_view id);
  // A tuning record (docs/method.md#tuning) carries the evaluations one
  // candidate's tuning simulated, under the id "<architecture>@tuning".
  static std::string tuningRecordId(const std::string& archId);
  // The architecture id of a tuning record's id; nullopt for any other id.
  static std::optional<std::string> parseTuningRecordId(std::string_view id);

 private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace tmsarch
