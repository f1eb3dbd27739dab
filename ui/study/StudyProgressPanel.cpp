#include "study/StudyProgressPanel.h"

#include <QGridLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QVBoxLayout>

namespace tmsarch::ui {
namespace {

// The study reports "verify" for valve placement plus verification.
QString stageTitle(const QString& stage) {
  if (stage == QLatin1String("enumerate")) return QObject::tr("Enumerate");
  if (stage == QLatin1String("verify") || stage == QLatin1String("valves")) return QObject::tr("Valves + verify");
  if (stage == QLatin1String("simulate")) return QObject::tr("Simulate");
  if (stage == QLatin1String("pareto")) return QObject::tr("Pareto");
  return stage;
}

QString canonicalStage(const QString& stage) {
  return stage == QLatin1String("valves") ? QStringLiteral("verify") : stage;
}

}  // namespace

StudyProgressPanel::StudyProgressPanel(QWidget* parent)
    : QWidget(parent), grid_(new QGridLayout), cancel_(new QPushButton(tr("&Cancel"))), status_(new QLabel) {
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(grid_);
  auto* bottom = new QHBoxLayout;
  status_->setWordWrap(true);
  bottom->addWidget(status_, 1);
  bottom->addWidget(cancel_);
  layout->addLayout(bottom);
  cancel_->setToolTip(tr("Stop the study; the architectures finished so far stay (Esc)"));
  cancel_->setEnabled(false);
  grid_->setColumnStretch(1, 1);
  for (const char* stage : {"enumerate", "verify", "simulate", "pareto"}) ensureBar(QString::fromLatin1(stage));
  connect(cancel_, &QPushButton::clicked, this, &StudyProgressPanel::cancelRequested);
  reset();
}

QProgressBar* StudyProgressPanel::ensureBar(const QString& rawStage) {
  const QString stage = canonicalStage(rawStage);
  if (auto it = bars_.find(stage); it != bars_.end()) return it->second;
  const int row = static_cast<int>(bars_.size());
  auto* bar = new QProgressBar;
  bar->setFormat(QStringLiteral("%v / %m"));
  bar->setTextVisible(true);
  auto* detail = new QLabel;
  detail->setMinimumWidth(160);
  grid_->addWidget(new QLabel(stageTitle(stage)), row, 0);
  grid_->addWidget(bar, row, 1);
  grid_->addWidget(detail, row, 2);
  bars_[stage] = bar;
  details_[stage] = detail;
  return bar;
}

void StudyProgressPanel::reset() {
  for (auto& [stage, bar] : bars_) {
    bar->setRange(0, 1);
    bar->setValue(0);
    details_[stage]->clear();
  }
}

void StudyProgressPanel::setStageProgress(const QString& rawStage, qint64 done, qint64 total, const QString& detail) {
  const QString stage = canonicalStage(rawStage);
  QProgressBar* bar = ensureBar(stage);
  // QProgressBar is int-based; counts this large are only states of an
  // exhaustive search, shown in thousands.
  const bool thousands = total > 1'000'000'000 || done > 1'000'000'000;
  const qint64 scale = thousands ? 1000 : 1;
  if (total > 0) {
    bar->setRange(0, static_cast<int>(total / scale));
    bar->setValue(static_cast<int>(std::min(done, total) / scale));
  } else {
    bar->setRange(0, 0);  // unknown total: busy indicator
  }
  details_[stage]->setText(detail);
}

void StudyProgressPanel::setRunning(bool running) {
  cancel_->setEnabled(running);
}

void StudyProgressPanel::setStatus(const QString& text) {
  status_->setText(text);
}

QProgressBar* StudyProgressPanel::bar(const QString& stage) const {
  auto it = bars_.find(canonicalStage(stage));
  return it == bars_.end() ? nullptr : it->second;
}

QString StudyProgressPanel::status() const {
  return status_->text();
}

}  // namespace tmsarch::ui
