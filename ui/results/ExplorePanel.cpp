#include "ui/results/ExplorePanel.h"

#include <QFileDialog>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QVBoxLayout>

#include "ui/results/MetricBrushes.h"
#include "ui/results/ParallelCoordinatesView.h"
#include "ui/results/SelectionExport.h"
#include "ui/study/StudyResults.h"

namespace tmsarch::ui {

ExplorePanel::ExplorePanel(StudyResults* results, MetricBrushes* brushes, ArchitectureSelection* selection,
                           ChosenFront* front, QWidget* parent)
    : QWidget(parent),
      results_(results),
      brushes_(brushes),
      view_(new ParallelCoordinatesView(results, brushes, selection, front)),
      summary_(new QLabel),
      clear_(new QPushButton(tr("C&lear Brushes"))),
      export_(new QPushButton(tr("E&xport Selection…"))) {
  summary_->setWordWrap(true);
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  clear_->setToolTip(tr("Remove every brushed range: all architectures are shown again"));
  export_->setToolTip(tr("Write the architectures that pass every brush, with all their metrics, as CSV"));
  auto* bar = new QHBoxLayout;
  bar->addWidget(summary_, 1);
  bar->addWidget(clear_);
  bar->addWidget(export_);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addLayout(bar);
  // Fourteen axes need about a thousand pixels: narrower, the view scrolls
  // sideways rather than crush the titles. A resizable scroll area would
  // squeeze the view down to its minimum width, where titles of six lines
  // ("weighted pack heat exchange [kWh], no better direction") lose their
  // first line; the view's size hint is the width it reads at.
  view_->setMinimumWidth(view_->sizeHint().width());
  auto* scroll = new QScrollArea;
  scroll->setWidget(view_);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  layout->addWidget(scroll, 1);
  connect(view_, &ParallelCoordinatesView::brushEdited, this, &ExplorePanel::brushEdited);
  connect(clear_, &QPushButton::clicked, this, [this] {
    if (!brushes_->active()) return;
    brushes_->clearAll();
    emit brushEdited();
  });
  connect(export_, &QPushButton::clicked, this, &ExplorePanel::exportWithDialog);
  connect(brushes_, &MetricBrushes::changed, this, &ExplorePanel::updateSummary);
  connect(results_, &StudyResults::reset, this, &ExplorePanel::updateSummary);
  connect(results_, &StudyResults::architectureAdded, this, &ExplorePanel::updateSummary);
  updateSummary();
}

void ExplorePanel::updateSummary() {
  const int shown = static_cast<int>(brushes_->passingRows().size());
  clear_->setEnabled(brushes_->active());
  export_->setEnabled(shown > 0);
  if (!brushes_->active()) {
    summary_->setText(tr("All %1 architecture(s); drag up or down on an axis to keep a range.").arg(results_->count()));
    return;
  }
  summary_->setText(tr("<b>%1 of %2 architecture(s)</b> in every brushed range: %3")
                        .arg(shown)
                        .arg(results_->count())
                        .arg(brushes_->summary().toHtmlEscaped()));
}

bool ExplorePanel::exportSelection(const QString& path) {
  QString error;
  const std::vector<int> rows = brushes_->passingRows();
  if (!writeSelectionCsv(*results_, rows, path, &error)) {
    emit statusMessage(error);
    return false;
  }
  emit statusMessage(tr("%1 architecture(s) written to %2").arg(rows.size()).arg(path));
  return true;
}

void ExplorePanel::exportWithDialog() {
  const QString path = chooser_ ? chooser_()
                                : QFileDialog::getSaveFileName(this, tr("Export Selection"),
                                                               QStringLiteral("selection.csv"), tr("CSV (*.csv)"));
  if (!path.isEmpty()) exportSelection(path);
}

}  // namespace tmsarch::ui
