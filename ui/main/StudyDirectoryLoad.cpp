#include "ui/main/StudyDirectoryLoad.h"

namespace tmsarch::ui {

LoadedStudy loadStudyDirectory(const std::string& dir, int threads, const TaskProgress& progress) {
  StudyDirectoryOptions options;
  options.threads = threads;
  options.progress = progress;
  return readStudyDirectory(dir, options);
}

}  // namespace tmsarch::ui
