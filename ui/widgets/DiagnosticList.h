#pragma once

#include <QListWidget>
#include <vector>

#include "core/model/Diagnostic.h"
#include "core/model/Project.h"

namespace tmsarch::ui {

// Validation messages shown next to the thing they are about: each row says
// what is wrong and how to fix it; hidden when there is nothing to say.
class DiagnosticList : public QListWidget {
  Q_OBJECT
 public:
  explicit DiagnosticList(QWidget* parent = nullptr);
  // With the project they are about, problems read in its words
  // (UserWords.h); without, as problems of a file the user picked.
  void setDiagnostics(const std::vector<Diagnostic>& diagnostics, const Project* project = nullptr);
  // Rows start with the file's name and the place in it ("bad.csv, line
  // 4: ..."): for problems in a file the user picked, not in the project.
  void setShowLocation(bool show) { showLocation_ = show; }

 private:
  bool showLocation_ = false;
};

}  // namespace tmsarch::ui
