#include "ui/study/ObjectiveScenarioList.h"

#include <QLabel>
#include <QListWidget>
#include <QStringList>
#include <QVBoxLayout>
#include <algorithm>

#include "core/study/Objective.h"
#include "ui/document/ProjectDocument.h"
#include "ui/study/ObjectiveWords.h"

namespace tmsarch::ui {

ObjectiveScenarioList::ObjectiveScenarioList(ProjectDocument* document, QWidget* parent)
    : QWidget(parent), document_(document), list_(new QListWidget), hint_(new QLabel) {
  auto* title = new QLabel(tr("Scenarios it &reads"));
  title->setBuddy(list_);
  list_->setToolTip(
      tr("Tick the scenarios whose runs the objective sums (with the scenario weights); none ticked: "
         "the dynamic scenarios"));
  hint_->setWordWrap(true);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(title);
  layout->addWidget(list_, 1);
  layout->addWidget(hint_);
  connect(list_, &QListWidget::itemChanged, this, &ObjectiveScenarioList::itemToggled);
  connect(document_, &ProjectDocument::projectChanged, this, &ObjectiveScenarioList::refresh);
  refresh();
}

void ObjectiveScenarioList::refresh() {
  const Project& p = document_->project();
  const ObjectiveSpec spec = objectiveOf(p);
  // The project's scenarios, then any the objective names that the project
  // no longer has (a problem the Problems panel names), so that it can be
  // cleared here.
  QStringList names;
  for (const Scenario& s : p.scenarios) names << QString::fromStdString(s.name);
  for (const std::string& s : spec.scenarios)
    if (!names.contains(QString::fromStdString(s))) names << QString::fromStdString(s);
  refreshing_ = true;
  // Rows are kept while the names are the same: this runs inside the signal
  // of the very row that was ticked.
  bool same = list_->count() == names.size();
  for (int i = 0; same && i < names.size(); ++i) same = list_->item(i)->data(Qt::UserRole).toString() == names[i];
  if (!same) {
    list_->clear();
    for (const QString& name : names) {
      auto* item = new QListWidgetItem(list_);
      item->setData(Qt::UserRole, name);
      item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsUserCheckable | Qt::ItemIsSelectable);
    }
  }
  for (int i = 0; i < list_->count(); ++i) {
    QListWidgetItem* item = list_->item(i);
    const std::string name = item->data(Qt::UserRole).toString().toStdString();
    const Scenario* s = p.findScenario(name);
    item->setText(!s                                   ? tr("%1 (not in the project)").arg(QString::fromStdString(name))
                  : s->kind == Scenario::Kind::Dynamic ? tr("%1 (dynamic)").arg(QString::fromStdString(name))
                                                       : QString::fromStdString(name));
    const bool listed = std::find(spec.scenarios.begin(), spec.scenarios.end(), name) != spec.scenarios.end();
    item->setCheckState(listed ? Qt::Checked : Qt::Unchecked);
  }
  refreshing_ = false;
  QStringList read;
  for (const std::string& s : objectiveScenarios(p)) read << QString::fromStdString(s);
  const bool anyDynamic = std::any_of(p.scenarios.begin(), p.scenarios.end(),
                                      [](const Scenario& s) { return s.kind == Scenario::Kind::Dynamic; });
  if (!spec.scenarios.empty())
    hint_->setText(tr("It reads the ticked scenarios."));
  else if (anyDynamic)
    hint_->setText(tr("None ticked: it reads the dynamic scenarios (%1), the default.").arg(read.join(", ")));
  else
    hint_->setText(tr("None ticked: the project has no dynamic scenario, so it reads all of them, the default."));
}

void ObjectiveScenarioList::itemToggled() {
  if (refreshing_) return;
  std::vector<std::string> ticked;
  for (int i = 0; i < list_->count(); ++i)
    if (list_->item(i)->checkState() == Qt::Checked)
      ticked.push_back(list_->item(i)->data(Qt::UserRole).toString().toStdString());
  editObjective(document_, tr("Change objective scenarios"), [&](ObjectiveSpec& s) { s.scenarios = ticked; });
}

}  // namespace tmsarch::ui
