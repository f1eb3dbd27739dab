#pragma once

#include <QMainWindow>
#include <QString>
#include <vector>

class QDockWidget;
class QToolButton;

namespace tmsarch::ui {

// The Results tab as a workspace of panels (the architecture table, the
// drawing, the Pareto chart, all metrics, the explanation, the front steps,
// the comparison, the time series, the discovery curve): each a dock that can be moved,
// tabbed with another, floated, closed (View → Panels brings it back) and
// maximised to the whole workspace and back. The arrangement is kept
// between runs (QSettings, with a version so that a layout of an older set
// of panels is ignored rather than half applied); "Reset layout" returns to
// the default one, chosen for the screen (1280×800 or 1920×1080 and up).
class ResultsWorkspace : public QMainWindow {
  Q_OBJECT
 public:
  explicit ResultsWorkspace(QWidget* parent = nullptr);
  ~ResultsWorkspace() override;

  // Wraps a panel in a dock. `name` keys the saved layout and must not change.
  QDockWidget* addPanel(QWidget* panel, const QString& name, const QString& title, const QString& toolTip = QString());
  // Puts the panels in the default arrangement, read the saved one if any.
  // Call once, after every addPanel.
  void finishSetup();

  QDockWidget* dockOf(const QWidget* panel) const;
  const std::vector<QDockWidget*>& docks() const { return docks_; }
  // Shows a panel and brings it to the front of its tab group.
  void showPanel(QWidget* panel);
  // The panel is shown and not hidden behind another of its tab group.
  bool isPanelInFront(const QWidget* panel) const;

  // One panel fills the workspace; the others are hidden until restored.
  void maximise(QWidget* panel);
  void restoreFromMaximised();
  QWidget* maximisedPanel() const { return maximised_; }
  QToolButton* maximiseButton(const QWidget* panel) const;
  QToolButton* closeButton(const QWidget* panel) const;

  void resetLayout();
  void saveLayout() const;
  bool restoreLayout();  // false when nothing saved (or of another version)

  // The version of the saved layout; raise it when panels are added or renamed
  // (2: the front steps).
  static constexpr int LayoutVersion = 2;
  // Wide: three columns (1920×1080 and up); otherwise two (1280×800).
  static bool wideScreen(int width);

 protected:
  void showEvent(QShowEvent* event) override;

 private:
  void arrange(bool wide);
  void applyDefaultSizes();

  std::vector<QDockWidget*> docks_;
  QWidget* maximised_ = nullptr;
  QByteArray beforeMaximise_;
  bool sizesPending_ = true;  // default sizes are applied once the workspace has its size
  bool restored_ = false;
};

}  // namespace tmsarch::ui
