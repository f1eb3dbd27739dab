#include "study/PipelineStages.h"

namespace tmsarch::ui {

StudyStages pipelineStages() {
  return defaultStudyStages();
}

}  // namespace tmsarch::ui
