#pragma once

#include <QWidget>

#include "core/model/Mode.h"

class QComboBox;
class QLineEdit;
class QSpinBox;

namespace tmsarch::ui {

class BandEdit;

// The data of one mode besides its graph: number, name and the conditions
// the supervisory controller matches (docs/method.md#modes-and-groups, docs/method.md#mode-selection). Emits the whole
// edited mode so the owner records one undoable step per field change.
class ModeConditionsForm : public QWidget {
  Q_OBJECT
 public:
  explicit ModeConditionsForm(QWidget* parent = nullptr);
  void setMode(const Mode* mode);  // nullptr disables the form; never emits
  QLineEdit* nameEdit() const { return name_; }

 signals:
  void modeEdited(const tmsarch::Mode& mode, const QString& what);

 private:
  void emitEdited(const QString& what);

  Mode mode_;
  QSpinBox* number_;
  QLineEdit* name_;
  QComboBox* season_;
  QComboBox* vehicle_;
  BandEdit* ambient_;
  QComboBox* cabin_;
  QComboBox* cabinAction_;
  BandEdit* battery_;
  QComboBox* batteryAction_;
  BandEdit* drivetrain_;
  QComboBox* drivetrainAction_;
};

}  // namespace tmsarch::ui
