#pragma once

#include <QWidget>

class QCheckBox;
class QComboBox;
class QSpinBox;

namespace tmsarch::ui {

class ProjectDocument;

// The study settings of the project (docs/method.md#enumeration, docs/method.md#files): sampled sequences,
// seed, branching policy, exhaustive search, threads and the robust front's
// parameter samples (docs/method.md#robust-front).
class StudySettingsForm : public QWidget {
  Q_OBJECT
 public:
  explicit StudySettingsForm(ProjectDocument* document, QWidget* parent = nullptr);
  QSpinBox* uncertaintySamplesEdit() const { return uncertaintySamples_; }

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
};

}  // namespace tmsarch::ui
