#include "ui/results/PremiseBanner.h"

#include <QGridLayout>
#include <QLabel>
#include <QStringList>
#include <QToolButton>
#include <cstdint>

#include "core/study/Objective.h"
#include "core/study/PremiseCheck.h"
#include "ui/study/StudyResults.h"

namespace tmsarch::ui {
namespace {

// The ids, or the first `most` of them and how many more.
QString idList(const std::vector<std::string>& ids, std::size_t most = SIZE_MAX) {
  QStringList out;
  for (std::size_t i = 0; i < ids.size() && i < most; ++i) out << QString::fromStdString(ids[i]);
  if (ids.size() > most) out << QObject::tr("%n more", nullptr, static_cast<int>(ids.size() - most));
  return out.isEmpty() ? QObject::tr("none") : out.join(QStringLiteral(", "));
}

}  // namespace

PremiseBanner::PremiseBanner(StudyResults* results, QWidget* parent)
    : QFrame(parent), results_(results), summary_(new QLabel), details_(new QLabel), more_(new QToolButton) {
  setFrameShape(QFrame::StyledPanel);
  summary_->setWordWrap(true);
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  details_->setWordWrap(true);
  details_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  details_->hide();
  more_->setText(tr("Details"));
  more_->setCheckable(true);
  more_->setAutoRaise(true);
  more_->setToolTip(tr("Show or hide every target's tally behind the summary"));
  auto* layout = new QGridLayout(this);
  layout->setContentsMargins(6, 2, 6, 2);
  layout->setVerticalSpacing(2);
  layout->addWidget(summary_, 0, 0);
  layout->addWidget(more_, 0, 1, Qt::AlignTop);
  layout->addWidget(details_, 1, 0, 1, 2);
  layout->setColumnStretch(0, 1);
  connect(more_, &QToolButton::toggled, details_, &QLabel::setVisible);
  connect(results_, &StudyResults::reset, this, &PremiseBanner::refresh);
  connect(results_, &StudyResults::finalized, this, &PremiseBanner::refresh);
  refresh();
}

QString PremiseBanner::text() const {
  return summary_->text() + QLatin1Char('\n') + details_->text();
}

QString PremiseBanner::summary() const {
  return summary_->text();
}

QString PremiseBanner::details() const {
  return details_->text();
}

bool PremiseBanner::detailsShown() const {
  return details_->isVisible();
}

void PremiseBanner::refresh() {
  const StudyResult* study = results_->finalResult();
  if (!study) {
    warning_ = false;
    summary_->clear();
    details_->clear();
    hide();
    return;
  }
  const ObjectiveSpec& spec = study->objective.spec;
  const QString name = spec.preset.empty() ? tr("a custom objective") : QString::fromStdString(spec.preset);
  const QString formula = QString::fromStdString(signedObjectiveFormula(spec));
  QStringList lines;
  lines << tr("Ranked by %1: %2").arg(name, formula);
  if (!study->objective.note.empty()) lines << QString::fromStdString(study->objective.note);
  const PremiseCheck premise = checkPremise(results_->project(), *study);
  QStringList tallies;
  int metByAll = 0;
  for (const TargetTally& t : premise.targets) {
    tallies << QString::fromStdString(tallyLine(t));
    metByAll += t.missed() == 0 ? 1 : 0;
  }
  if (!tallies.isEmpty()) lines << tallies.join(QStringLiteral("; "));
  for (const std::string& w : premise.warnings) lines << tr("Warning: %1").arg(QString::fromStdString(w));
  warning_ = !premise.holds();

  // The summary, two lines at most in the Pareto panel at 1280 x 800: the
  // objective's name, how many targets every architecture met, the
  // warnings counted and tuning's change to the front; the formula and
  // every tally are in the details.
  QStringList summary;
  summary << tr("Ranked by %1").arg(name);
  if (!premise.targets.empty()) summary << tr("%1 of %2 targets met by all").arg(metByAll).arg(premise.targets.size());
  if (warning_)
    summary << tr("Warning: %n missed target(s) not counted", nullptr, static_cast<int>(premise.warnings.size()));
  if (study->tuning.ran) {
    const TuningSummary& t = study->tuning;
    summary
        << tr("Tuned %1: entered the front %2; left %3").arg(t.candidates).arg(idList(t.entered, 3), idList(t.left, 3));
    lines << tr("Tuning %n architecture(s): entered the front %1; left it %2.", nullptr, t.candidates)
                 .arg(idList(t.entered), idList(t.left));
  }
  summary_->setText(summary.join(QStringLiteral(" · ")));
  details_->setText(lines.join(QStringLiteral("\n")));
  summary_->setToolTip(details_->text());
  // A missed target the objective ignores is the one thing to notice here.
  setStyleSheet(warning_ ? QStringLiteral("QFrame { background: #fff3cd; }") : QString());
  show();
}

}  // namespace tmsarch::ui
