#pragma once

#include <QString>

#include "ui/main/BackgroundTask.h"

namespace tmsarch::ui {

class StudyResults;

// Writes a PDF or HTML report (by the file extension) of the finished study;
// false with the reason in `error`. `progress` counts building the document
// as the first step, then each block of the PDF drawn and the file moved
// into place (an HTML file is one step).
bool writeReport(const StudyResults& results, const QString& path, QString* error, const TaskProgress& progress = {});

}  // namespace tmsarch::ui
