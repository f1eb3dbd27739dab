#include "ui/modes/ModeEditor.h"

#include <QAction>
#include <QApplication>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QSplitter>
#include <QStyle>
#include <QToolBar>
#include <QVBoxLayout>
#include <algorithm>

#include "core/model/ModeAnalysis.h"
#include "ui/document/ProjectDocument.h"
#include "ui/modes/ConstraintGraphScene.h"
#include "ui/modes/ModeConditionsForm.h"
#include "ui/widgets/DiagnosticList.h"
#include "ui/widgets/ModelLabels.h"
#include "ui/widgets/UserWords.h"
#include "ui/widgets/ZoomableGraphicsView.h"

namespace tmsarch::ui {
namespace {

QString componentId(const Project& p, int c) {
  return c >= 0 && c < static_cast<int>(p.components.size()) ? QString::fromStdString(p.components[c].id)
                                                             : QStringLiteral("?");
}

int nextModeNumber(const Project& p) {
  int n = 0;
  for (const auto& m : p.modes) n = std::max(n, m.number);
  return n + 1;
}

// "{LCC,CAB} pump LCC; {RAD1,CHL} pump CHL; idle: DT" for the hint line.
QString groupSummary(const Project& p, int modeIndex) {
  const Mode& mode = p.modes[modeIndex];
  if (mode.edges.empty()) return QObject::tr("No heat transfers yet: drag from one component to another.");
  std::vector<Diagnostic> problems;
  const ModeAnalysis a = analyzeMode(p, modeIndex, &problems);
  QStringList parts;
  for (const auto& g : a.groups) {
    QStringList ids;
    for (int c : g.components) ids << componentId(p, c);
    QString part = QStringLiteral("{%1}").arg(ids.join(','));
    if (g.drivingPump >= 0) part += QObject::tr(" pump %1").arg(componentId(p, g.drivingPump));
    parts << part;
  }
  QStringList idle;
  for (int c : a.idle) idle << componentId(p, c);
  QString text = QObject::tr("Groups: %1").arg(parts.join(QStringLiteral("; ")));
  if (!idle.isEmpty()) text += QObject::tr("; idle: %1").arg(idle.join(','));
  return text;
}

}  // namespace

ModeEditor::ModeEditor(ProjectDocument* document, QWidget* parent)
    : QWidget(parent),
      document_(document),
      list_(new QListWidget),
      scene_(new ConstraintGraphScene(this)),
      view_(new ZoomableGraphicsView),
      form_(new ModeConditionsForm),
      problems_(new DiagnosticList),
      groups_(new QLabel) {
  auto* style = QApplication::style();
  add_ = new QAction(style->standardIcon(QStyle::SP_FileDialogNewFolder), tr("&Add Mode"), this);
  add_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_M));
  add_->setToolTip(tr("Add an empty operating mode (Ctrl+Shift+M)"));
  duplicate_ = new QAction(style->standardIcon(QStyle::SP_FileDialogContentsView), tr("D&uplicate Mode"), this);
  duplicate_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_D));
  duplicate_->setToolTip(tr("Copy the selected mode with a new number (Ctrl+D)"));
  remove_ = new QAction(style->standardIcon(QStyle::SP_TrashIcon), tr("&Remove Mode"), this);
  remove_->setToolTip(tr("Remove the selected mode"));
  deleteTransfer_ = new QAction(style->standardIcon(QStyle::SP_DialogDiscardButton), tr("Delete Heat Transfer"), this);
  deleteTransfer_->setShortcut(QKeySequence::Delete);
  deleteTransfer_->setShortcutContext(Qt::WidgetWithChildrenShortcut);
  deleteTransfer_->setToolTip(tr("Remove the selected heat transfers (Del)"));
  for (auto* a : {add_, duplicate_, remove_}) a->setShortcutContext(Qt::WindowShortcut);

  auto* modesPane = new QWidget;
  auto* modesLayout = new QVBoxLayout(modesPane);
  modesLayout->setContentsMargins(0, 0, 0, 0);
  auto* modeBar = new QToolBar;
  modeBar->addAction(add_);
  modeBar->addAction(duplicate_);
  modeBar->addAction(remove_);
  modesLayout->addWidget(new QLabel(tr("<b>Operating modes</b>")));
  modesLayout->addWidget(list_);
  modesLayout->addWidget(modeBar);
  list_->setToolTip(tr("The operating modes the architecture must be reconfigurable into"));
  // Long mode names wrap instead of being cut off.
  list_->setWordWrap(true);
  list_->setTextElideMode(Qt::ElideNone);
  list_->setResizeMode(QListView::Adjust);
  list_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);

  auto* canvasPane = new QWidget;
  auto* canvasLayout = new QVBoxLayout(canvasPane);
  canvasLayout->setContentsMargins(0, 0, 0, 0);
  auto* canvasBar = new QToolBar;
  canvasBar->addAction(deleteTransfer_);
  canvasLayout->addWidget(new QLabel(tr("<b>Constraint graph</b> — drag from the heat source to the heat sink")));
  view_->setScene(scene_);
  view_->setMinimumSize(360, 320);
  canvasLayout->addWidget(view_, 1);
  groups_->setWordWrap(true);
  canvasLayout->addWidget(groups_);
  canvasLayout->addWidget(problems_);
  canvasLayout->addWidget(canvasBar);

  auto* formPane = new QWidget;
  auto* formLayout = new QVBoxLayout(formPane);
  formLayout->setContentsMargins(0, 0, 0, 0);
  formLayout->addWidget(new QLabel(tr("<b>Conditions</b>")));
  formLayout->addWidget(form_);
  formLayout->addStretch();

  auto* splitter = new QSplitter;
  splitter->addWidget(modesPane);
  splitter->addWidget(canvasPane);
  splitter->addWidget(formPane);
  splitter->setStretchFactor(1, 1);
  splitter->setSizes({220, 600, 320});
  auto* layout = new QHBoxLayout(this);
  layout->addWidget(splitter);
  addAction(deleteTransfer_);

  connect(list_, &QListWidget::currentRowChanged, this, [this](int row) {
    if (row == current_) return;
    current_ = row;
    refreshDetail();  // the list itself must not be rebuilt inside its own signal
  });
  connect(scene_, &ConstraintGraphScene::heatTransferDrawn, this, &ModeEditor::addHeatTransfer);
  connect(scene_, &ConstraintGraphScene::deleteRequested, this, &ModeEditor::removeHeatTransfers);
  connect(deleteTransfer_, &QAction::triggered, this, [this] { removeHeatTransfers(scene_->selectedHeatTransfers()); });
  connect(add_, &QAction::triggered, this, [this] { addMode(false); });
  connect(duplicate_, &QAction::triggered, this, [this] { addMode(true); });
  connect(remove_, &QAction::triggered, this, &ModeEditor::removeMode);
  connect(form_, &ModeConditionsForm::modeEdited, this, [this](const Mode& edited, const QString& what) {
    const int m = current_;
    document_->edit(what, [&](Project& p) {
      if (m >= 0 && m < static_cast<int>(p.modes.size())) p.modes[m] = edited;
    });
  });
  connect(document_, &ProjectDocument::projectChanged, this, &ModeEditor::refresh);
  current_ = document_->project().modes.empty() ? -1 : 0;
  refresh();
}

void ModeEditor::setCurrentMode(int index) {
  current_ = index;
  refresh();
}

void ModeEditor::refresh() {
  const Project& p = document_->project();
  const int count = static_cast<int>(p.modes.size());
  current_ = count == 0 ? -1 : std::clamp(current_, 0, count - 1);
  {
    const QSignalBlocker block(list_);
    list_->clear();
    const QIcon warning = QApplication::style()->standardIcon(QStyle::SP_MessageBoxWarning);
    for (int m = 0; m < count; ++m) {
      auto* item = new QListWidgetItem(modeTitle(p.modes[m]), list_);
      const auto problems = document_->diagnosticsUnder("/modes/" + std::to_string(m));
      item->setToolTip(modeTitle(p.modes[m]));
      if (!problems.empty()) {
        item->setIcon(warning);
        item->setToolTip(modeTitle(p.modes[m]) + QStringLiteral("\n") + problemInUserWords(p, problems.front()));
      }
    }
    list_->setCurrentRow(current_);
  }
  refreshDetail();
}

void ModeEditor::refreshDetail() {
  const Project& p = document_->project();
  scene_->showMode(p, current_);
  view_->refit();
  form_->setMode(current_ >= 0 ? &p.modes[current_] : nullptr);
  groups_->setText(current_ >= 0 ? groupSummary(p, current_) : tr("No modes: add one."));
  problems_->setDiagnostics(
      current_ >= 0 ? document_->diagnosticsUnder("/modes/" + std::to_string(current_)) : std::vector<Diagnostic>{},
      &p);
  duplicate_->setEnabled(current_ >= 0);
  remove_->setEnabled(current_ >= 0);
}

void ModeEditor::addHeatTransfer(int from, int to) {
  const Project& p = document_->project();
  if (current_ < 0) return;
  const auto& edges = p.modes[current_].edges;
  if (std::find(edges.begin(), edges.end(), HeatTransfer{from, to}) != edges.end()) {
    emit statusMessage(tr("%1 → %2 is already required in this mode").arg(componentId(p, from), componentId(p, to)));
    return;
  }
  const int m = current_;
  document_->edit(tr("Add heat transfer %1 → %2").arg(componentId(p, from), componentId(p, to)), [&](Project& q) {
    q.modes[m].edges.push_back({from, to});
  });
}

void ModeEditor::removeHeatTransfers(const std::vector<int>& edges) {
  if (current_ < 0 || edges.empty()) return;
  const int m = current_;
  document_->edit(edges.size() == 1 ? tr("Delete heat transfer") : tr("Delete %1 heat transfers").arg(edges.size()),
                  [&](Project& q) {
                    auto& list = q.modes[m].edges;
                    for (auto it = edges.rbegin(); it != edges.rend(); ++it)
                      if (*it >= 0 && *it < static_cast<int>(list.size())) list.erase(list.begin() + *it);
                  });
}

void ModeEditor::addMode(bool duplicateCurrent) {
  const Project& p = document_->project();
  Mode mode;
  if (duplicateCurrent && current_ >= 0) {
    mode = p.modes[current_];
    mode.name += " (copy)";
  } else {
    mode.name = "new mode";
  }
  mode.number = nextModeNumber(p);
  // Last, where its number (the next free one) puts it in the list.
  const int index = static_cast<int>(p.modes.size());
  current_ = index;
  document_->edit(duplicateCurrent ? tr("Duplicate mode") : tr("Add mode"),
                  [&](Project& q) { q.modes.insert(q.modes.begin() + index, mode); });
}

void ModeEditor::removeMode() {
  if (current_ < 0) return;
  const int m = current_;
  document_->edit(tr("Remove mode %1").arg(document_->project().modes[m].number),
                  [&](Project& q) { q.modes.erase(q.modes.begin() + m); });
}

}  // namespace tmsarch::ui
