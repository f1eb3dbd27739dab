#pragma once

#include <QGroupBox>

class QComboBox;
class QLabel;
class QPushButton;

namespace tmsarch::ui {

class InputNote;
class ObjectiveScenarioList;
class ObjectiveTermTable;
class ProjectDocument;

// The project's objective in the Study tab (docs/method.md#objective): a
// preset, or the terms one by one (ObjectiveTermTable) and the scenarios it
// reads (ObjectiveScenarioList), each change one undoable edit of the
// project; the formula as it will be computed; and, for a project that
// states no objective, the note that Eq. 9 is used. The preset list shows
// "custom" when the terms are no preset's, and choosing a preset replaces
// the terms (the scenarios ticked stay).
class ObjectiveEditor : public QGroupBox {
  Q_OBJECT
 public:
  explicit ObjectiveEditor(ProjectDocument* document, QWidget* parent = nullptr);
  QComboBox* presetChoice() const { return preset_; }
  ObjectiveTermTable* terms() const { return terms_; }
  ObjectiveScenarioList* scenarios() const { return scenarios_; }
  QPushButton* addTermButton() const { return add_; }
  QPushButton* removeTermButton() const { return remove_; }
  InputNote* inputNote() const { return input_; }
  QLabel* formula() const { return formula_; }
  QLabel* note() const { return note_; }

 private:
  void refresh();

  ProjectDocument* document_;
  QComboBox* preset_;
  ObjectiveTermTable* terms_;
  ObjectiveScenarioList* scenarios_;
  QPushButton* add_;
  QPushButton* remove_;
  InputNote* input_;
  QLabel* formula_;
  QLabel* note_;
};

}  // namespace tmsarch::ui
