#pragma once

#include <string>

#include "core/study/StudyDirectoryReader.h"
#include "ui/main/BackgroundTask.h"

namespace tmsarch::ui {

// readStudyDirectory with time series, in the steps the open dialog counts
// (StudyDirectoryOptions::progress).
LoadedStudy loadStudyDirectory(const std::string& dir, int threads, const TaskProgress& progress = {});

}  // namespace tmsarch::ui
