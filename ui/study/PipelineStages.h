#pragma once

#include "study/StudyStages.h"

namespace tmsarch::ui {

// The engine stages the application runs: defaultStudyStages() of the study
// library.
StudyStages pipelineStages();

}  // namespace tmsarch::ui
