#pragma once

#include <memory>
#include <string>

#include "core/study/DirectoryLock.h"

namespace tmsarch {

// The output folder of a study, written so that no reader ever sees a
// partial one (docs/method.md#faults). Everything goes into a hidden staging
// folder beside the target (".NAME.tmp-XXXXXX", same file system); commit()
// marks it complete (run.json gets "complete": true, written last) and
// renames it into place, replacing an older finished folder whole in one
// atomic exchange. Until then the target is untouched: a run that is
// cancelled, fails or is killed leaves the previous folder (or none).
class StudyDirectory {
 public:
  // Locks the target, checks it can be replaced (missing, empty, or an
  // earlier study's folder; never a file or a foreign folder), removes what
  // dead runs left beside it, creates the staging folder and proves it
  // writable with a probe write, all before any computing. Throws InputError
  // naming the folder and the system's reason (read-only, full disk).
  explicit StudyDirectory(const std::string& target);
  // Takes up the staging folder a killed run of `target` left, to finish it
  // (study --resume): locks the target and adopts the newest staging folder
  // that holds `marker` (the interrupted run's record), leaving everything
  // else as it is. Throws InputError naming the folder when there is none.
  struct Resume {
    std::string marker;
  };
  StudyDirectory(const std::string& target, const Resume& resume);
  ~StudyDirectory();  // removes the staging folder unless committed, then unlocks
  StudyDirectory(const StudyDirectory&) = delete;
  StudyDirectory& operator=(const StudyDirectory&) = delete;

  const std::string& target() const { return target_; }
  const std::string& staging() const { return staging_; }  // where the files go

  // Writes the completion marker and moves the staging folder into place.
  // Throws InputError (with errno's reason) when that fails; the target is
  // then as it was before the run.
  void commit();
  bool committed() const { return committed_; }

  // Removes the staging folder now (cancel, failure); the target is left as
  // it was.
  void discard();

  // The marker readers check: DIR/run.json with "complete": true.
  static bool isComplete(const std::string& folder);

 private:
  std::string target_;
  std::string staging_;
  std::unique_ptr<DirectoryLock> lock_;
  bool committed_ = false;
};

}  // namespace tmsarch
