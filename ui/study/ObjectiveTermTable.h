#pragma once

#include <QTableWidget>

class QComboBox;

namespace tmsarch::ui {

class ProjectDocument;

// The terms of the project's objective, one row each (docs/method.md#objective):
// the quantity (a choice of the scenario quantities that may be a term, in
// words with the unit), which way it is better, the weight, and what the term
// is divided by — the largest value over the architectures compared (the
// paper's Eq. 9) or a fixed value in the quantity's unit. Each change is one
// undoable edit of the document. A weight or a fixed value that is no number
// above 0, a quantity that is a term already, or the removal of the last term
// is refused: refused() says why and the cell shows the stored value again.
class ObjectiveTermTable : public QTableWidget {
  Q_OBJECT
 public:
  enum Column { Metric, Better, Weight, DividedBy, Reference, ColumnCount };
  enum Normalisation { Largest = 0, Fixed = 1 };

  explicit ObjectiveTermTable(ProjectDocument* document, QWidget* parent = nullptr);

  QComboBox* metricChoice(int row) const;
  QComboBox* divisorChoice(int row) const;

  // A term on the first quantity that is none yet, weight 1, divided by its largest value.
  void addTerm();
  // The term of the current row.
  void removeCurrentTerm();

  QSize sizeHint() const override;

 signals:
  void refused(const QString& why);
  // An edit was taken (the note of an earlier refusal is out of date) or
  // took something with it, said in `what` when it did.
  void accepted(const QString& what);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void refresh();
  void cellEdited(int row, int column);
  void metricChosen(QComboBox* choice);
  void divisorChosen(QComboBox* choice);
  int rowOf(const QWidget* cellWidget) const;
  void showStoredValues();

  ProjectDocument* document_;
  bool refreshing_ = false;
};

}  // namespace tmsarch::ui
