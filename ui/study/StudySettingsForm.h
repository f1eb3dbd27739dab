#pragma once

#include <QWidget>

#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QSpinBox;

namespace tmsarch::ui {

class ObjectiveEditor;
class ProjectDocument;

// The study settings of the project (docs/method.md#enumeration, docs/method.md#files): sampled sequences,
// seed, branching policy, exhaustive search, threads and the robust front's
// parameter samples, seed and relative spreads (docs/method.md#robust-front),
// whether the front and the ranks after it are tuned, with the budget and
// the ranks (docs/method.md#tuning), and the objective
// (docs/method.md#objective).
class StudySettingsForm : public QWidget {
  Q_OBJECT
 public:
  explicit StudySettingsForm(ProjectDocument* document, QWidget* parent = nullptr);
  QSpinBox* uncertaintySamplesEdit() const { return uncertaintySamples_; }
  // One field per spread, in the order of schema::kSpreadFields, in percent.
  const std::vector<QDoubleSpinBox*>& spreadEdits() const { return spreads_; }
  ObjectiveEditor* objectiveEditor() const { return objective_; }
  QCheckBox* tuneEdit() const { return tune_; }
  QSpinBox* tuningBudgetEdit() const { return tuningBudget_; }
  QSpinBox* tuningRanksEdit() const { return tuningRanks_; }
  // Why tuning cannot be asked for (no tunable quantity); empty otherwise.
  QString tuningNote() const;

 private:
  void refresh();

  ProjectDocument* document_;
  QSpinBox* sequences_;
  QSpinBox* seed_;
  QComboBox* policy_;
  QCheckBox* exhaustive_;
  QSpinBox* threads_;
  QCheckBox* multiway_;
  QSpinBox* uncertaintySamples_;
  QSpinBox* uncertaintySeed_;
  std::vector<QDoubleSpinBox*> spreads_;
  QCheckBox* tune_;
  QSpinBox* tuningBudget_;
  QSpinBox* tuningRanks_;
  QLabel* tuningNote_;
  ObjectiveEditor* objective_ = nullptr;
};

}  // namespace tmsarch::ui
