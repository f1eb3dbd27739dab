#include "ui/modes/ModeConditionsForm.h"

#include <QComboBox>
#include <QFormLayout>
#include <QLineEdit>
#include <QSpinBox>

#include "ui/widgets/BandEdit.h"
#include "ui/widgets/ModelLabels.h"

namespace tmsarch::ui {
namespace {

template <typename Enum>
QComboBox* makeCombo(const std::vector<std::pair<Enum, QString>>& labels) {
  auto* combo = new QComboBox;
  for (const auto& [value, text] : labels) combo->addItem(text, static_cast<int>(value));
  return combo;
}

template <typename Enum>
void setCombo(QComboBox* combo, Enum value) {
  const QSignalBlocker block(combo);
  combo->setCurrentIndex(combo->findData(static_cast<int>(value)));
}

template <typename Enum>
Enum comboValue(const QComboBox* combo) {
  return static_cast<Enum>(combo->currentData().toInt());
}

}  // namespace

ModeConditionsForm::ModeConditionsForm(QWidget* parent)
    : QWidget(parent),
      number_(new QSpinBox),
      name_(new QLineEdit),
      season_(makeCombo(seasonLabels())),
      vehicle_(makeCombo(vehicleLabels())),
      ambient_(new BandEdit),
      cabin_(makeCombo(cabinNeedLabels())),
      cabinAction_(makeCombo(actionLabels())),
      battery_(new BandEdit),
      batteryAction_(makeCombo(actionLabels())),
      drivetrain_(new BandEdit),
      drivetrainAction_(makeCombo(actionLabels())) {
  season_->setObjectName(QStringLiteral("season"));
  auto* form = new QFormLayout(this);
  number_->setRange(1, 999);
  number_->setToolTip(tr("The mode number that scenarios and reports refer to"));
  name_->setToolTip(tr("A short description of the mode"));
  form->addRow(tr("&Number"), number_);
  form->addRow(tr("N&ame"), name_);
  form->addRow(tr("&Season"), season_);
  form->addRow(tr("&Vehicle"), vehicle_);
  form->addRow(tr("A&mbient"), ambient_);
  form->addRow(tr("&Cabin need"), cabin_);
  form->addRow(tr("Cabin action"), cabinAction_);
  form->addRow(tr("&Battery"), battery_);
  form->addRow(tr("Battery action"), batteryAction_);
  form->addRow(tr("&Drivetrain (max)"), drivetrain_);
  form->addRow(tr("Drivetrain action"), drivetrainAction_);

  connect(number_, &QSpinBox::editingFinished, this, [this] {
    if (number_->value() == mode_.number) return;
    mode_.number = number_->value();
    emitEdited(tr("Renumber mode"));
  });
  connect(name_, &QLineEdit::editingFinished, this, [this] {
    if (name_->text().toStdString() == mode_.name) return;
    mode_.name = name_->text().toStdString();
    emitEdited(tr("Rename mode"));
  });
  auto onCombo = [this](QComboBox* combo, auto apply, const QString& what) {
    connect(combo, &QComboBox::activated, this, [this, apply, what] {
      apply();
      emitEdited(what);
    });
  };
  onCombo(
      season_, [this] { mode_.conditions.season = comboValue<Season>(season_); }, tr("Change season"));
  onCombo(
      vehicle_, [this] { mode_.conditions.vehicle = comboValue<VehicleState>(vehicle_); }, tr("Change vehicle state"));
  onCombo(
      cabin_, [this] { mode_.conditions.cabin = comboValue<CabinNeed>(cabin_); }, tr("Change cabin need"));
  onCombo(
      cabinAction_, [this] { mode_.conditions.cabinAction = comboValue<ThermalAction>(cabinAction_); },
      tr("Change cabin action"));
  onCombo(
      batteryAction_, [this] { mode_.conditions.batteryAction = comboValue<ThermalAction>(batteryAction_); },
      tr("Change battery action"));
  onCombo(
      drivetrainAction_, [this] { mode_.conditions.drivetrainAction = comboValue<ThermalAction>(drivetrainAction_); },
      tr("Change drivetrain action"));
  connect(ambient_, &BandEdit::bandEdited, this, [this](const Band& b) {
    mode_.conditions.ambient_C = b;
    emitEdited(tr("Change ambient band"));
  });
  connect(battery_, &BandEdit::bandEdited, this, [this](const Band& b) {
    mode_.conditions.battery_C = b;
    emitEdited(tr("Change battery band"));
  });
  connect(drivetrain_, &BandEdit::bandEdited, this, [this](const Band& b) {
    mode_.conditions.drivetrain_C = b;
    emitEdited(tr("Change drivetrain band"));
  });
  setMode(nullptr);
}

void ModeConditionsForm::setMode(const Mode* mode) {
  setEnabled(mode != nullptr);
  mode_ = mode ? *mode : Mode{};
  {
    const QSignalBlocker blockNumber(number_), blockName(name_);
    number_->setValue(mode_.number);
    name_->setText(QString::fromStdString(mode_.name));
  }
  const ModeConditions& k = mode_.conditions;
  setCombo(season_, k.season);
  setCombo(vehicle_, k.vehicle);
  setCombo(cabin_, k.cabin);
  setCombo(cabinAction_, k.cabinAction);
  setCombo(batteryAction_, k.batteryAction);
  setCombo(drivetrainAction_, k.drivetrainAction);
  ambient_->setBand(k.ambient_C);
  battery_->setBand(k.battery_C);
  drivetrain_->setBand(k.drivetrain_C);
}

void ModeConditionsForm::emitEdited(const QString& what) {
  if (isEnabled()) emit modeEdited(mode_, what);
}

}  // namespace tmsarch::ui
