#pragma once

#include <QWidget>
#include <functional>

class QLabel;
class QPushButton;

namespace tmsarch::ui {

class ArchitectureSelection;
class ChosenFront;
class MetricBrushes;
class ParallelCoordinatesView;
class StudyResults;

// The parallel-coordinates view with what it selects in words ("12 of 40
// architectures: objective 0.12 – 0.34; ..."), a button that clears every
// brush and one that exports the selection as CSV.
class ExplorePanel : public QWidget {
  Q_OBJECT
 public:
  ExplorePanel(StudyResults* results, MetricBrushes* brushes, ArchitectureSelection* selection, ChosenFront* front,
               QWidget* parent = nullptr);

  ParallelCoordinatesView* view() const { return view_; }
  QLabel* summary() const { return summary_; }
  QPushButton* clearButton() const { return clear_; }
  QPushButton* exportButton() const { return export_; }
  // The architectures that pass every brush (all of them without brushes)
  // with their metrics; false with the reason in the status text on failure.
  bool exportSelection(const QString& path);
  // Replaces the file dialog of the export button (tests name the file).
  void setExportFileName(std::function<QString()> chooser) { chooser_ = std::move(chooser); }
  void exportWithDialog();

 signals:
  // A brush was drawn, moved or cleared by the user (not while dragging).
  void brushEdited();
  void statusMessage(const QString& text);

 private:
  void updateSummary();

  StudyResults* results_;
  MetricBrushes* brushes_;
  ParallelCoordinatesView* view_;
  QLabel* summary_;
  QPushButton* clear_;
  QPushButton* export_;
  std::function<QString()> chooser_;
};

}  // namespace tmsarch::ui
