#include "ui/study/ObjectiveEditor.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QStringList>
#include <QVBoxLayout>

#include "core/study/Objective.h"
#include "ui/document/ProjectDocument.h"
#include "ui/study/ObjectiveScenarioList.h"
#include "ui/study/ObjectiveTermTable.h"
#include "ui/study/ObjectiveWords.h"
#include "ui/widgets/InputNote.h"

namespace tmsarch::ui {
namespace {

const char* kCustom = "";

}  // namespace

ObjectiveEditor::ObjectiveEditor(ProjectDocument* document, QWidget* parent)
    : QGroupBox(tr("Objective (lower is better)"), parent),
      document_(document),
      preset_(new QComboBox),
      terms_(new ObjectiveTermTable(document)),
      scenarios_(new ObjectiveScenarioList(document)),
      add_(new QPushButton(tr("&Add term"))),
      remove_(new QPushButton(tr("Remo&ve term"))),
      input_(new InputNote),
      formula_(new QLabel),
      note_(new QLabel) {
  preset_->addItem(tr("paper's Eq. 9: energy + time to comfort"), QString::fromUtf8(kPaperEq9Preset.data()));
  preset_->addItem(tr("equal service: Eq. 9 + the pack's deficit to its targets"),
                   QString::fromUtf8(kEqualServicePreset.data()));
  preset_->setToolTip(
      tr("What the architectures are ranked by (lower is better). Eq. 9 assumes every architecture reaches the "
         "cabin and pack targets; equal service also counts how far the pack stays outside its target. Choosing a "
         "preset replaces the terms below"));
  // The presets' names are long: the list shortens them rather than widening
  // the Study tab past a 1024-pixel screen (the full name is in the list).
  preset_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  preset_->setMinimumContentsLength(14);
  add_->setToolTip(tr("Add a term on a quantity that is none yet, weight 1, divided by its largest value"));
  remove_->setToolTip(tr("Remove the term of the selected row (one term at least stays)"));
  formula_->setWordWrap(true);
  formula_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  note_->setWordWrap(true);
  auto* presetRow = new QHBoxLayout;
  auto* presetLabel = new QLabel(tr("Pr&eset"));
  presetLabel->setBuddy(preset_);
  presetRow->addWidget(presetLabel);
  presetRow->addWidget(preset_, 1);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(add_);
  buttons->addWidget(remove_);
  buttons->addStretch(1);
  auto* left = new QVBoxLayout;
  left->addLayout(presetRow);
  left->addWidget(terms_, 1);
  left->addLayout(buttons);
  left->addWidget(input_);
  left->addWidget(formula_);
  left->addWidget(note_);
  auto* columns = new QHBoxLayout(this);
  columns->addLayout(left, 3);
  columns->addWidget(scenarios_, 1);
  connect(preset_, &QComboBox::activated, this, [this](int index) {
    const std::optional<ObjectiveSpec> spec = objectivePreset(preset_->itemData(index).toString().toStdString());
    if (!spec) return;
    input_->clearNote();
    editObjective(document_, tr("Change objective"), [&](ObjectiveSpec& s) { s.terms = spec->terms; });
  });
  connect(add_, &QPushButton::clicked, terms_, &ObjectiveTermTable::addTerm);
  connect(remove_, &QPushButton::clicked, terms_, &ObjectiveTermTable::removeCurrentTerm);
  connect(terms_, &ObjectiveTermTable::refused, input_, &InputNote::refuse);
  connect(terms_, &ObjectiveTermTable::accepted, input_, [this](const QString& what) {
    if (what.isEmpty())
      input_->clearNote();
    else
      input_->removed(what);
  });
  connect(document_, &ProjectDocument::projectChanged, this, &ObjectiveEditor::refresh);
  refresh();
}

void ObjectiveEditor::refresh() {
  const Project& project = document_->project();
  const ObjectiveSpec spec = objectiveOf(project);
  const QSignalBlocker block(preset_);
  const QString name = QString::fromStdString(presetOfTerms(spec.terms));
  const bool isPreset = !name.isEmpty();
  const int custom = preset_->findData(QString::fromUtf8(kCustom));
  if (!isPreset && custom < 0) preset_->addItem(tr("custom: the terms below"), QString::fromUtf8(kCustom));
  if (isPreset && custom >= 0) preset_->removeItem(custom);
  preset_->setCurrentIndex(preset_->findData(isPreset ? name : QString::fromUtf8(kCustom)));
  QStringList scenarios;
  for (const std::string& s : objectiveScenarios(project)) scenarios << QString::fromStdString(s);
  formula_->setText(tr("j = %1, over %2").arg(objectiveFormulaText(spec), scenarios.join(", ")));
  const std::string note = objectiveNote(project);
  note_->setText(QString::fromStdString(note));
  note_->setVisible(!note.empty());
}

}  // namespace tmsarch::ui
