#pragma once

#include <QListWidget>
#include <vector>

#include "core/model/Diagnostic.h"
#include "core/model/Project.h"
#include "ui/widgets/UserWords.h"

namespace tmsarch::ui {

// Every problem of the project in one list, in the user's words
// (UserWords.h); a double click (or Return) on one asks to be taken there.
class ProblemsPanel : public QListWidget {
  Q_OBJECT
 public:
  explicit ProblemsPanel(QWidget* parent = nullptr);
  void setProblems(const Project& project, const std::vector<Diagnostic>& diagnostics);
  // The target of a row (Area::None for the "no problems" row).
  ProblemTarget targetOf(int row) const;

 signals:
  void problemActivated(const tmsarch::ui::ProblemTarget& target);

 private:
  std::vector<ProblemTarget> targets_;
};

}  // namespace tmsarch::ui
