#pragma once

#include <QWidget>

#include "core/model/Mode.h"

class QLineEdit;

namespace tmsarch::ui {

// A temperature band as two fields, "from" and "to" in degC; an empty field
// is an open side (-inf / +inf), which is how the mode table states "< 20".
class BandEdit : public QWidget {
  Q_OBJECT
 public:
  explicit BandEdit(QWidget* parent = nullptr);
  Band band() const;
  void setBand(const Band& band);  // does not emit bandEdited

 signals:
  void bandEdited(const tmsarch::Band& band);

 private:
  QLineEdit* lo_;
  QLineEdit* hi_;
};

}  // namespace tmsarch::ui
