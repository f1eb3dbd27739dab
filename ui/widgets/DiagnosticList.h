#pragma once

#include <QListWidget>
#include <vector>

#include "model/Diagnostic.h"

namespace tmsarch::ui {

// Validation messages shown next to the thing they are about: each row says
// what is wrong and how to fix it; hidden when there is nothing to say.
class DiagnosticList : public QListWidget {
  Q_OBJECT
 public:
  explicit DiagnosticList(QWidget* parent = nullptr);
  void setDiagnostics(const std::vector<Diagnostic>& diagnostics);
};

}  // namespace tmsarch::ui
