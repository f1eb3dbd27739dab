#include "ui/results/ArchitectureTablePanel.h"

#include <QCheckBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLineEdit>
#include <QMouseEvent>
#include <QTableView>
#include <QVBoxLayout>

#include "ui/results/ArchitectureTableModel.h"
#include "ui/study/StudyResults.h"

namespace tmsarch::ui {

ArchitectureTablePanel::ArchitectureTablePanel(StudyResults* results, ArchitectureSelection* selection, QWidget* parent)
    : QWidget(parent),
      results_(results),
      selection_(selection),
      model_(new ArchitectureTableModel(results, this)),
      proxy_(new ArchitectureFilterProxy(results, this)),
      table_(new QTableView),
      filter_(new QLineEdit),
      verifiedOnly_(new QCheckBox(tr("&verified only"))),
      paretoOnly_(new QCheckBox(tr("Pareto &only"))) {
  proxy_->setSourceModel(model_);
  table_->setModel(proxy_);
  table_->setSortingEnabled(true);
  table_->sortByColumn(ArchitectureTableModel::Id, Qt::AscendingOrder);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->verticalHeader()->hide();
  table_->verticalHeader()->setDefaultSectionSize(20);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->setToolTip(
      tr("Click a header to sort; the selected architecture is shown everywhere; Ctrl+click a second one to "
         "compare the two side by side"));
  table_->viewport()->installEventFilter(this);
  filter_->setPlaceholderText(tr("Filter by id (Ctrl+F)"));
  filter_->setClearButtonEnabled(true);
  filter_->setToolTip(tr("Show only architectures whose id contains this text"));
  verifiedOnly_->setToolTip(tr("Hide architectures that failed verification"));
  paretoOnly_->setToolTip(tr("Show only architectures on the Pareto front"));

  auto* bar = new QHBoxLayout;
  bar->addWidget(filter_, 1);
  bar->addWidget(verifiedOnly_);
  bar->addWidget(paretoOnly_);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addLayout(bar);
  layout->addWidget(table_, 1);

  connect(filter_, &QLineEdit::textChanged, proxy_, &ArchitectureFilterProxy::setIdFilter);
  connect(verifiedOnly_, &QCheckBox::toggled, proxy_, &ArchitectureFilterProxy::setVerifiedOnly);
  connect(paretoOnly_, &QCheckBox::toggled, proxy_, &ArchitectureFilterProxy::setParetoOnly);
  connect(table_->selectionModel(), &QItemSelectionModel::currentRowChanged, this, [this](const QModelIndex& current) {
    if (current.isValid()) selection_->setCurrent(proxy_->mapToSource(current).row());
    // After the click has selected its row alone, the compared row joins it.
    QMetaObject::invokeMethod(this, &ArchitectureTablePanel::showCompared, Qt::QueuedConnection);
  });
  connect(selection_, &ArchitectureSelection::currentChanged, this, &ArchitectureTablePanel::showSelection);
  connect(selection_, &ArchitectureSelection::compareChanged, this, [this] {
    const QModelIndex source = model_->index(selection_->current(), 0);
    const QModelIndex shown = source.isValid() ? proxy_->mapFromSource(source) : QModelIndex();
    if (shown.isValid())
      table_->selectionModel()->select(shown, QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
    else
      table_->clearSelection();
    showCompared();
  });
  connect(results_, &StudyResults::reset, this, [this] { showSelection(selection_->current()); });
  // The tuning columns only for a tuned study: otherwise they are empty.
  auto showTuning = [this] {
    const StudyResult* study = results_->finalResult();
    const bool tuned = study && study->tuning.ran;
    table_->setColumnHidden(ArchitectureTableModel::TunedObjective, !tuned);
    table_->setColumnHidden(ArchitectureTableModel::Gain, !tuned);
  };
  connect(results_, &StudyResults::reset, this, showTuning);
  connect(results_, &StudyResults::finalized, this, showTuning);
  showTuning();
}

bool ArchitectureTablePanel::eventFilter(QObject* watched, QEvent* event) {
  if (watched != table_->viewport() || event->type() != QEvent::MouseButtonPress)
    return QWidget::eventFilter(watched, event);
  auto* mouse = static_cast<QMouseEvent*>(event);
  if (mouse->button() != Qt::LeftButton || !(mouse->modifiers() & Qt::ControlModifier)) return false;
  const QModelIndex at = table_->indexAt(mouse->position().toPoint());
  if (!at.isValid()) return true;
  const int row = proxy_->mapToSource(at).row();
  if (selection_->current() < 0)
    selection_->setCurrent(row);
  else if (row != selection_->current())
    selection_->setCompare(row == selection_->compare() ? -1 : row);
  return true;  // the current row stays where it is
}

void ArchitectureTablePanel::showCompared() {
  const QModelIndex source = model_->index(selection_->compare(), 0);
  const QModelIndex shown = source.isValid() ? proxy_->mapFromSource(source) : QModelIndex();
  if (shown.isValid()) table_->selectionModel()->select(shown, QItemSelectionModel::Select | QItemSelectionModel::Rows);
}

int ArchitectureTablePanel::selectedRow() const {
  const QModelIndex current = table_->selectionModel()->currentIndex();
  return current.isValid() ? proxy_->mapToSource(current).row() : -1;
}

void ArchitectureTablePanel::showSelection(int row) {
  if (row == selectedRow()) return;
  const QModelIndex source = model_->index(row, 0);
  const QModelIndex shown = source.isValid() ? proxy_->mapFromSource(source) : QModelIndex();
  if (!shown.isValid()) {
    table_->clearSelection();
    return;
  }
  table_->selectionModel()->setCurrentIndex(shown, QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
  table_->scrollTo(shown);
  showCompared();
}

}  // namespace tmsarch::ui
