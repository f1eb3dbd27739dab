#include "ui/results/FrontStepsPanel.h"

#include <QHeaderView>
#include <QLabel>
#include <QSignalBlocker>
#include <QTableWidget>
#include <QVBoxLayout>

#include "core/study/StudyMetrics.h"
#include "ui/results/MetricText.h"
#include "ui/study/StudyResults.h"

namespace tmsarch::ui {
namespace {

// The objective's decimals as every table of the project shows it; the gain
// per part, a fraction of a gain, with two more so that its first digits show.
QString objectiveNumber(double value, int moreDecimals = 0) {
  return QString::number(value, 'f', metricDecimals(StudyMetric::Objective) + moreDecimals);
}

QTableWidgetItem* cell(const QString& text, bool number) {
  auto* item = new QTableWidgetItem(text);
  item->setFlags(Qt::ItemIsSelectable | Qt::ItemIsEnabled);
  if (number) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  return item;
}

}  // namespace

FrontStepsPanel::FrontStepsPanel(StudyResults* results, ArchitectureSelection* selection, QWidget* parent)
    : QWidget(parent), results_(results), selection_(selection), table_(new QTableWidget), summary_(new QLabel) {
  table_->setColumnCount(ColumnCount);
  const QString objective = metricName(StudyMetric::Objective);
  // Short headers, so that five columns fit half a 1280-pixel screen; the
  // tooltips say them in full.
  table_->setHorizontalHeaderLabels(
      {tr("from"), tr("to"), tr("added valves\nand junctions"), tr("objective\ngained"), tr("gained per\nadded part")});
  table_->horizontalHeaderItem(AddedParts)
      ->setToolTip(tr("The %1 of the more complex architecture minus that of the simpler one: valves, T-junctions "
                      "and cross-junctions added")
                       .arg(metricName(StudyMetric::ComplexityFactor)));
  table_->horizontalHeaderItem(Gain)->setToolTip(
      tr("How much lower (better) the %1 of the more complex architecture is").arg(objective));
  table_->horizontalHeaderItem(GainPerPart)
      ->setToolTip(
          tr("The %1 gained divided by the parts added: what each added valve or junction buys").arg(objective));
  table_->verticalHeader()->hide();
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setWordWrap(false);
  table_->horizontalHeader()->setDefaultAlignment(Qt::AlignCenter);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  table_->setToolTip(tr("Click a step to select its more complex architecture in every panel"));
  summary_->setWordWrap(true);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(summary_);
  layout->addWidget(table_, 1);
  connect(table_, &QTableWidget::cellClicked, this, [this](int row, int) {
    if (row < 0 || row >= static_cast<int>(steps_.size())) return;
    selection_->setCurrent(results_->rowOf(steps_[static_cast<std::size_t>(row)].to));
  });
  connect(results_, &StudyResults::reset, this, &FrontStepsPanel::rebuild);
  connect(selection_, &ArchitectureSelection::currentChanged, this, &FrontStepsPanel::followSelection);
  rebuild();
}

void FrontStepsPanel::rebuild() {
  // The front is known when the study has finished: the architectures
  // arriving during a run have no objective yet.
  steps_ = frontSteps(results_->architectures());
  table_->setRowCount(static_cast<int>(steps_.size()));
  for (int r = 0; r < static_cast<int>(steps_.size()); ++r) {
    const FrontStep& s = steps_[static_cast<std::size_t>(r)];
    const std::optional<double> perPart = s.gainPerPart();
    table_->setItem(r, From, cell(QString::fromStdString(s.from), false));
    table_->setItem(r, To, cell(QString::fromStdString(s.to), false));
    table_->setItem(r, AddedParts, cell(QString::number(s.addedParts), true));
    table_->setItem(r, Gain, cell(objectiveNumber(s.gain), true));
    table_->setItem(r, GainPerPart, cell(perPart ? objectiveNumber(*perPart, 2) : QStringLiteral("–"), true));
  }
  if (results_->count() == 0)
    summary_->setText(tr("Run a study to see what each step up the front buys."));
  else if (steps_.empty())
    summary_->setText(results_->isFinal() ? tr("The front has a single architecture: there is no step up it.")
                                          : tr("The steps are known when the study has finished."));
  else
    summary_->setText(tr("%n step(s) up the front over %1 and %2, from the simplest architecture on it to the most "
                         "complex; a click selects the step's more complex architecture.",
                         nullptr, static_cast<int>(steps_.size()))
                          .arg(metricName(StudyMetric::ComplexityFactor), metricName(StudyMetric::Objective)));
  followSelection(selection_->current());
}

void FrontStepsPanel::followSelection(int row) {
  const QSignalBlocker block(table_);
  const ArchitectureResult* current = results_->at(row);
  for (int r = 0; r < static_cast<int>(steps_.size()); ++r)
    if (current && steps_[static_cast<std::size_t>(r)].to == current->arch.id) {
      table_->selectRow(r);
      return;
    }
  table_->clearSelection();
}

QString FrontStepsPanel::summaryText() const {
  return summary_->text();
}

}  // namespace tmsarch::ui
