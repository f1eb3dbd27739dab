#include "ui/widgets/ProblemsPanel.h"

#include <QApplication>
#include <QStyle>

namespace tmsarch::ui {

ProblemsPanel::ProblemsPanel(QWidget* parent) : QListWidget(parent) {
  setWordWrap(true);
  setToolTip(tr("Every problem of the project; double-click one to go to it"));
  auto go = [this](QListWidgetItem* item) {
    const ProblemTarget t = targetOf(row(item));
    if (t.area != ProblemTarget::Area::None) emit problemActivated(t);
  };
  connect(this, &QListWidget::itemDoubleClicked, this, go);
  connect(this, &QListWidget::itemActivated, this, go);
}

void ProblemsPanel::setProblems(const Project& project, const std::vector<Diagnostic>& diagnostics) {
  clear();
  targets_.clear();
  const QIcon warning = QApplication::style()->standardIcon(QStyle::SP_MessageBoxWarning);
  for (const Diagnostic& d : diagnostics) {
    auto* item = new QListWidgetItem(warning, problemLine(project, d), this);
    item->setToolTip(tr("Double-click to go there"));
    targets_.push_back(problemTarget(d));
  }
  if (diagnostics.empty()) addItem(tr("No problems: the project can be studied."));
}

ProblemTarget ProblemsPanel::targetOf(int row) const {
  return row >= 0 && row < static_cast<int>(targets_.size()) ? targets_[static_cast<std::size_t>(row)]
                                                             : ProblemTarget{};
}

}  // namespace tmsarch::ui
