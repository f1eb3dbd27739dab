#pragma once

#include <QWidget>
#include <functional>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLineEdit;
class QListWidget;
class QTableWidget;
class QAction;

namespace tmsarch {
struct Project;
}

namespace tmsarch::ui {

class DiagnosticList;
class InputNote;
class ProjectDocument;

// The component library (docs/method.md#modes-and-groups): list of main components; the selected
// one's id, name, kind, optional pump and device parameters (defaults from
// its kind, resources/calibration.md), with the validation messages about it.
class ComponentLibraryEditor : public QWidget {
  Q_OBJECT
 public:
  explicit ComponentLibraryEditor(ProjectDocument* document, QWidget* parent = nullptr);

  int currentComponent() const { return current_; }
  void setCurrentComponent(int index);
  QListWidget* componentList() const { return list_; }
  QAction* addComponentAction() const { return add_; }
  QAction* removeComponentAction() const { return remove_; }
  QCheckBox* pumpCheck() const { return hasPump_; }
  QLineEdit* idEdit() const { return id_; }
  QDoubleSpinBox* pumpHead() const { return head_; }
  InputNote* note() const { return note_; }

 private:
  void refresh();
  void refreshDetail();
  void editCurrent(const QString& what, const std::function<void(tmsarch::Project&, int)>& change);

  ProjectDocument* document_;
  int current_ = -1;
  bool refreshing_ = false;
  QListWidget* list_;
  QLineEdit* id_;
  QLineEdit* name_;
  QComboBox* kind_;
  QCheckBox* hasPump_;
  QComboBox* pumpSide_;
  QDoubleSpinBox* head_;
  QDoubleSpinBox* maxFlow_;
  QDoubleSpinBox* efficiency_;
  QTableWidget* params_;
  QLineEdit* priority_;
  DiagnosticList* problems_;
  InputNote* note_;
  QAction* add_;
  QAction* remove_;
};

}  // namespace tmsarch::ui
