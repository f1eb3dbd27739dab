#pragma once

#include <QWidget>
#include <memory>

class QLabel;
class QTableWidget;
class QThread;
class QTimer;

namespace tmsarch {
struct FrontExplanation;
}

namespace tmsarch::ui {

class MetricBrushes;
class StudyResults;

// Beside the Pareto chart: which structural features set the Pareto
// architectures apart, or, while a brush is active, the brushed ones
// (docs/method.md#explaining-the-front). The same explanation as the report
// and `tmsarch-cli explain` (explainFront): the plain-words rule, what every
// member shares, the held-out accuracy of the tree, its rules and the
// features ranked by permutation importance. The features are read from the
// results on the GUI thread; the tree, its cross-validation and the
// permutation ranking run on a worker thread, so that a study of thousands
// of architectures does not freeze the window while it learns.
class ExplanationPanel : public QWidget {
  Q_OBJECT
 public:
  ExplanationPanel(StudyResults* results, MetricBrushes* brushes, QWidget* parent = nullptr);
  ~ExplanationPanel() override;

  QLabel* title() const { return title_; }
  QLabel* summary() const { return summary_; }
  QLabel* accuracy() const { return accuracy_; }
  QTableWidget* rules() const { return rules_; }
  QTableWidget* ranking() const { return ranking_; }
  // The explanation shown; null before a study has finished, while one is
  // being learnt, or when the brushes hold no verified architecture.
  const FrontExplanation* explanation() const { return explanation_.get(); }
  // Explains again now (brush changes are gathered for a moment first, so
  // that a drag does not explain at every step). Returns before the
  // explanation is learnt; a refresh while one is learnt learns again after.
  void refresh();
  // Brush changes still being gathered, or an explanation being learnt.
  bool isPending() const;

 private:
  struct Job;
  void learnt();
  void display(Job& job);

  StudyResults* results_;
  MetricBrushes* brushes_;
  QLabel* title_;
  QLabel* summary_;
  QLabel* accuracy_;
  QTableWidget* rules_;
  QTableWidget* ranking_;
  QTimer* pending_;
  std::unique_ptr<FrontExplanation> explanation_;
  std::shared_ptr<Job> job_;         // the one being learnt
  std::unique_ptr<QThread> worker_;  // learning job_, or null
  bool again_ = false;               // refreshed while job_ was learnt
};

}  // namespace tmsarch::ui
