#pragma once

#include <QWidget>
#include <vector>

class QComboBox;
class QLabel;
class QTableWidget;

namespace tmsarch::ui {

class ArchitectureScene;
class ArchitectureSelection;
class StudyResults;
class ZoomableGraphicsView;

// The selected architecture drawn from its Graphviz layout, with a mode
// selector (closed valves greyed, each group's loop in its colour, flows
// from the hydraulic solution) and its valve schedule.
class ArchitectureViewPanel : public QWidget {
  Q_OBJECT
 public:
  ArchitectureViewPanel(StudyResults* results, ArchitectureSelection* selection, QWidget* parent = nullptr);

  QComboBox* modeSelector() const { return mode_; }
  ArchitectureScene* scene() const { return scene_; }
  ZoomableGraphicsView* view() const { return view_; }
  QTableWidget* schedule() const { return schedule_; }
  int shownArchitecture() const { return shown_; }
  int shownMode() const;  // index into Project::modes, -1 for the plain architecture

 private:
  void redraw();
  void fillModes();
  void fillSchedule();
  std::vector<double> lineFlows(int modeIndex, QString* error) const;

  StudyResults* results_;
  ArchitectureSelection* selection_;
  int shown_ = -1;
  QComboBox* mode_;
  ArchitectureScene* scene_;
  ZoomableGraphicsView* view_;
  QLabel* info_;
  QTableWidget* schedule_;
};

}  // namespace tmsarch::ui
