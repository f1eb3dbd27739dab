#include "ui/results/PremiseBanner.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QStringList>

#include "core/study/Objective.h"
#include "core/study/PremiseCheck.h"
#include "ui/study/StudyResults.h"

namespace tmsarch::ui {

PremiseBanner::PremiseBanner(StudyResults* results, QWidget* parent)
    : QFrame(parent), results_(results), label_(new QLabel) {
  setFrameShape(QFrame::StyledPanel);
  label_->setWordWrap(true);
  label_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(6, 3, 6, 3);
  layout->addWidget(label_, 1);
  connect(results_, &StudyResults::reset, this, &PremiseBanner::refresh);
  connect(results_, &StudyResults::finalized, this, &PremiseBanner::refresh);
  refresh();
}

QString PremiseBanner::text() const {
  return label_->text();
}

void PremiseBanner::refresh() {
  const StudyResult* study = results_->finalResult();
  if (!study) {
    warning_ = false;
    label_->clear();
    hide();
    return;
  }
  const ObjectiveSpec& spec = study->objective.spec;
  QStringList lines;
  lines << tr("Ranked by %1: %2")
               .arg(spec.preset.empty() ? tr("a custom objective") : QString::fromStdString(spec.preset),
                    QString::fromStdString(signedObjectiveFormula(spec)));
  if (!study->objective.note.empty()) lines << QString::fromStdString(study->objective.note);
  const PremiseCheck premise = checkPremise(results_->project(), *study);
  QStringList tallies;
  for (const TargetTally& t : premise.targets) tallies << QString::fromStdString(tallyLine(t));
  if (!tallies.isEmpty()) lines << tallies.join(QStringLiteral("; "));
  for (const std::string& w : premise.warnings) lines << tr("Warning: %1").arg(QString::fromStdString(w));
  warning_ = !premise.holds();
  label_->setText(lines.join(QStringLiteral("\n")));
  // A missed target the objective ignores is the one thing to notice here.
  setStyleSheet(warning_ ? QStringLiteral("QFrame { background: #fff3cd; }") : QString());
  show();
}

}  // namespace tmsarch::ui
