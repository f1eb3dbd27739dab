#include "ui/main/ResultsWorkspace.h"

#include <QApplication>
#include <QDockWidget>
#include <QHBoxLayout>
#include <QLabel>
#include <QScreen>
#include <QSettings>
#include <QShowEvent>
#include <QStyle>
#include <QTabBar>
#include <QToolButton>
#include <algorithm>

namespace tmsarch::ui {
namespace {

const char* const LayoutKey = "results/layout";
const char* const LayoutVersionKey = "results/layoutVersion";

// The title bar of a panel: its name and the maximise, float and close
// buttons. Dragging the bar (the label lets the events through) moves the
// dock as with the native bar; a double click maximises it.
class PanelTitleBar : public QWidget {
 public:
  PanelTitleBar(QDockWidget* dock, ResultsWorkspace* workspace) : QWidget(dock), dock_(dock), workspace_(workspace) {
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(6, 1, 2, 1);
    layout->setSpacing(2);
    title_ = new QLabel(dock->windowTitle());
    title_->setAttribute(Qt::WA_TransparentForMouseEvents);
    QFont bold = title_->font();
    bold.setBold(true);
    title_->setFont(bold);
    layout->addWidget(title_, 1);
    QStyle* style = QApplication::style();
    auto button = [&](QStyle::StandardPixmap icon, const QString& tip) {
      auto* b = new QToolButton;
      b->setIcon(style->standardIcon(icon, nullptr, this));
      b->setToolTip(tip);
      b->setAutoRaise(true);
      b->setIconSize(QSize(12, 12));
      layout->addWidget(b);
      return b;
    };
    maximise_ = button(QStyle::SP_TitleBarMaxButton, QObject::tr("Maximise: fill the Results tab with this panel "
                                                                 "(click again to restore the others)"));
    maximise_->setObjectName(QStringLiteral("maximise"));
    maximise_->setCheckable(true);
    auto* floatButton = button(QStyle::SP_TitleBarNormalButton, QObject::tr("Float: a window of its own (double-click "
                                                                            "its title to dock it again)"));
    floatButton->setObjectName(QStringLiteral("float"));
    close_ = button(QStyle::SP_TitleBarCloseButton, QObject::tr("Close the panel (View → Panels shows it again)"));
    close_->setObjectName(QStringLiteral("close"));
    QObject::connect(maximise_, &QToolButton::clicked, this, [this](bool on) {
      if (on)
        workspace_->maximise(dock_->widget());
      else
        workspace_->restoreFromMaximised();
    });
    QObject::connect(floatButton, &QToolButton::clicked, this, [this] { dock_->setFloating(!dock_->isFloating()); });
    QObject::connect(close_, &QToolButton::clicked, dock_, &QDockWidget::close);
    QObject::connect(dock, &QDockWidget::windowTitleChanged, title_, &QLabel::setText);
  }

  QToolButton* maximiseButton() const { return maximise_; }
  QToolButton* closeButton() const { return close_; }

  QSize sizeHint() const override { return QWidget::sizeHint().expandedTo(QSize(80, 20)); }

 protected:
  void mouseDoubleClickEvent(QMouseEvent*) override {
    if (dock_->isFloating())
      dock_->setFloating(false);
    else
      maximise_->click();
  }

 private:
  QDockWidget* dock_;
  ResultsWorkspace* workspace_;
  QLabel* title_;
  QToolButton* maximise_;
  QToolButton* close_;
};

PanelTitleBar* titleBarOf(const QDockWidget* dock) {
  return dock ? static_cast<PanelTitleBar*>(dock->titleBarWidget()) : nullptr;
}

}  // namespace

ResultsWorkspace::ResultsWorkspace(QWidget* parent) : QMainWindow(parent) {
  setObjectName(QStringLiteral("resultsWorkspace"));
  // A window inside the Results tab: its panels fill it (no central widget).
  setWindowFlags(Qt::Widget);
  setDockOptions(AnimatedDocks | AllowNestedDocks | AllowTabbedDocks | GroupedDragging);
  setDockNestingEnabled(true);
  setTabPosition(Qt::AllDockWidgetAreas, QTabWidget::North);
}

ResultsWorkspace::~ResultsWorkspace() {
  saveLayout();
}

bool ResultsWorkspace::wideScreen(int width) {
  return width >= 1800;
}

QDockWidget* ResultsWorkspace::addPanel(QWidget* panel, const QString& name, const QString& title,
                                        const QString& toolTip) {
  auto* dock = new QDockWidget(title, this);
  dock->setObjectName(name);
  dock->setWidget(panel);
  dock->setToolTip(toolTip);
  dock->setFeatures(QDockWidget::DockWidgetClosable | QDockWidget::DockWidgetMovable |
                    QDockWidget::DockWidgetFloatable);
  dock->setTitleBarWidget(new PanelTitleBar(dock, this));
  dock->toggleViewAction()->setToolTip(toolTip);
  // Closing the maximised panel brings the others back.
  connect(dock, &QDockWidget::visibilityChanged, this, [this, dock](bool visible) {
    if (!visible && maximised_ == dock->widget() && dock->isHidden()) restoreFromMaximised();
  });
  docks_.push_back(dock);
  return dock;
}

QDockWidget* ResultsWorkspace::dockOf(const QWidget* panel) const {
  for (QDockWidget* d : docks_)
    if (d->widget() == panel || (d->widget() && d->widget()->isAncestorOf(panel))) return d;
  return nullptr;
}

QToolButton* ResultsWorkspace::maximiseButton(const QWidget* panel) const {
  PanelTitleBar* bar = titleBarOf(dockOf(panel));
  return bar ? bar->maximiseButton() : nullptr;
}

QToolButton* ResultsWorkspace::closeButton(const QWidget* panel) const {
  PanelTitleBar* bar = titleBarOf(dockOf(panel));
  return bar ? bar->closeButton() : nullptr;
}

void ResultsWorkspace::finishSetup() {
  if (!restoreLayout()) {
    const QScreen* screen = QGuiApplication::primaryScreen();
    arrange(wideScreen(screen ? screen->availableGeometry().width() : 1280));
  }
}

void ResultsWorkspace::arrange(bool wide) {
  auto dock = [this](const char* name) { return findChild<QDockWidget*>(QString::fromLatin1(name)); };
  QDockWidget* table = dock("table");
  QDockWidget* drawing = dock("drawing");
  QDockWidget* comparison = dock("comparison");
  QDockWidget* discovery = dock("discovery");
  QDockWidget* pareto = dock("pareto");
  QDockWidget* metrics = dock("metrics");
  QDockWidget* explanation = dock("explanation");
  QDockWidget* steps = dock("frontsteps");
  QDockWidget* series = dock("timeseries");
  for (QDockWidget* d : docks_) {
    removeDockWidget(d);
    d->setFloating(false);
  }
  // Left column: the table over the charts (Pareto, all metrics, the
  // explanation and the front steps in tabs); then the drawing (with the
  // comparison and the discovery curve in tabs) and the time series, in a
  // column of its own on a wide screen. On a 1280-pixel one the drawing takes
  // the whole right column and the time series is a tab beside the charts:
  // under the drawing it left the drawing's canvas 150 px of an 800-pixel
  // screen (the panel spends some 190 px on its mode row, legend and valve
  // schedule) and its own two charts 100 px each.
  addDockWidget(Qt::LeftDockWidgetArea, table);
  splitDockWidget(table, drawing, Qt::Horizontal);
  if (wide) splitDockWidget(drawing, series, Qt::Horizontal);
  splitDockWidget(table, pareto, Qt::Vertical);
  tabifyDockWidget(pareto, metrics);
  tabifyDockWidget(metrics, explanation);
  tabifyDockWidget(explanation, steps);
  if (!wide) tabifyDockWidget(steps, series);
  tabifyDockWidget(drawing, comparison);
  tabifyDockWidget(comparison, discovery);
  for (QDockWidget* d : docks_) d->show();
  pareto->raise();
  drawing->raise();
  sizesPending_ = true;
  if (isVisible()) applyDefaultSizes();
}

void ResultsWorkspace::applyDefaultSizes() {
  sizesPending_ = false;
  auto dock = [this](const char* name) { return findChild<QDockWidget*>(QString::fromLatin1(name)); };
  const int w = std::max(width(), 800);
  const int h = std::max(height(), 500);
  if (dockWidgetArea(dock("timeseries")) == Qt::LeftDockWidgetArea && wideScreen(w + 40) &&
      !tabifiedDockWidgets(dock("drawing")).contains(dock("timeseries"))) {
    resizeDocks({dock("table"), dock("drawing"), dock("timeseries")}, {w * 36 / 100, w * 36 / 100, w * 28 / 100},
                Qt::Horizontal);
  } else {
    // The left column holds the time series too: at 52 % its legend stays
    // on one row; the drawing's height, not its width, bounds its canvas.
    resizeDocks({dock("table"), dock("drawing")}, {w * 52 / 100, w * 48 / 100}, Qt::Horizontal);
  }
  resizeDocks({dock("table"), dock("pareto")}, {h * 42 / 100, h * 58 / 100}, Qt::Vertical);
}

void ResultsWorkspace::showEvent(QShowEvent* event) {
  QMainWindow::showEvent(event);
  if (sizesPending_ && !restored_) applyDefaultSizes();
  sizesPending_ = false;
}

void ResultsWorkspace::resetLayout() {
  if (maximised_) restoreFromMaximised();
  restored_ = false;
  arrange(wideScreen(window()->width()));
}

void ResultsWorkspace::showPanel(QWidget* panel) {
  QDockWidget* d = dockOf(panel);
  if (!d) return;
  if (maximised_ && maximised_ != d->widget()) restoreFromMaximised();
  d->show();
  d->raise();
}

bool ResultsWorkspace::isPanelInFront(const QWidget* panel) const {
  const QDockWidget* d = dockOf(panel);
  if (!d || d->isHidden()) return false;
  if (d->isFloating()) return true;
  for (const QTabBar* bar : findChildren<QTabBar*>(QString(), Qt::FindDirectChildrenOnly)) {
    if (bar->isHidden()) continue;
    for (int i = 0; i < bar->count(); ++i)
      if (bar->tabText(i) == d->windowTitle()) return bar->currentIndex() == i;
  }
  return true;
}

void ResultsWorkspace::maximise(QWidget* panel) {
  QDockWidget* d = dockOf(panel);
  if (!d) return;
  if (maximised_) restoreFromMaximised();
  beforeMaximise_ = saveState(LayoutVersion);
  maximised_ = d->widget();
  if (d->isFloating()) d->setFloating(false);
  for (QDockWidget* other : docks_)
    if (other != d) other->hide();
  d->show();
  if (PanelTitleBar* bar = titleBarOf(d)) {
    bar->maximiseButton()->setChecked(true);
    bar->maximiseButton()->setIcon(QApplication::style()->standardIcon(QStyle::SP_TitleBarNormalButton));
  }
}

void ResultsWorkspace::restoreFromMaximised() {
  if (!maximised_) return;
  QDockWidget* d = dockOf(maximised_);
  maximised_ = nullptr;
  restoreState(beforeMaximise_, LayoutVersion);
  beforeMaximise_.clear();
  if (PanelTitleBar* bar = titleBarOf(d)) {
    bar->maximiseButton()->setChecked(false);
    bar->maximiseButton()->setIcon(QApplication::style()->standardIcon(QStyle::SP_TitleBarMaxButton));
  }
}

void ResultsWorkspace::saveLayout() const {
  QSettings settings;
  settings.setValue(QLatin1String(LayoutVersionKey), LayoutVersion);
  // A maximised panel is a moment's view: the arrangement under it is kept.
  settings.setValue(QLatin1String(LayoutKey), maximised_ ? beforeMaximise_ : saveState(LayoutVersion));
}

bool ResultsWorkspace::restoreLayout() {
  QSettings settings;
  if (settings.value(QLatin1String(LayoutVersionKey)).toInt() != LayoutVersion) return false;
  const QByteArray state = settings.value(QLatin1String(LayoutKey)).toByteArray();
  if (state.isEmpty()) return false;
  // Every panel must be placed by the saved state; one it does not know is
  // put back in the default arrangement rather than lost.
  arrange(false);
  restored_ = restoreState(state, LayoutVersion);
  return restored_;
}

}  // namespace tmsarch::ui
