#include "ui/widgets/BandEdit.h"

#include <QDoubleValidator>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <cmath>

namespace tmsarch::ui {
namespace {

QString sideText(double v) {
  return std::isfinite(v) ? QString::number(v) : QString();
}

double sideValue(const QLineEdit* edit, double open) {
  bool ok = false;
  const double v = edit->text().trimmed().toDouble(&ok);
  return ok ? v : open;
}

}  // namespace

BandEdit::BandEdit(QWidget* parent) : QWidget(parent), lo_(new QLineEdit), hi_(new QLineEdit) {
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  for (auto* edit : {lo_, hi_}) {
    edit->setValidator(new QDoubleValidator(-273.15, 1000, 3, edit));
    edit->setPlaceholderText(tr("open"));
    edit->setMaximumWidth(80);
    connect(edit, &QLineEdit::editingFinished, this, [this] { emit bandEdited(band()); });
  }
  lo_->setToolTip(tr("Lower bound in degC; empty = no lower bound"));
  hi_->setToolTip(tr("Upper bound in degC; empty = no upper bound"));
  layout->addWidget(lo_);
  layout->addWidget(new QLabel(QStringLiteral("…")));
  layout->addWidget(hi_);
  layout->addWidget(new QLabel(QStringLiteral("°C")));
  layout->addStretch();
}

Band BandEdit::band() const {
  Band b;
  b.lo = sideValue(lo_, -INFINITY);
  b.hi = sideValue(hi_, INFINITY);
  return b;
}

void BandEdit::setBand(const Band& band) {
  const QSignalBlocker blockLo(lo_), blockHi(hi_);
  lo_->setText(sideText(band.lo));
  hi_->setText(sideText(band.hi));
}

}  // namespace tmsarch::ui
