#pragma once

#include <string>

#include "core/study/StudyDirectoryReader.h"
#include "ui/main/BackgroundTask.h"

namespace tmsarch::ui {

// readStudyDirectory in steps the open dialog can count: the results,
// project and architecture files are the first step, then every time-series
// file parsed is one (most of the bytes of a study). The same checks and
// refusals as readStudyDirectory with time series (a study written without
// series has none to read; one with some but not all is refused).
LoadedStudy loadStudyDirectory(const std::string& dir, int threads, const TaskProgress& progress = {});

}  // namespace tmsarch::ui
