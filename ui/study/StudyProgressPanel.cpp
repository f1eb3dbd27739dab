#include "ui/study/StudyProgressPanel.h"

#include <QGridLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QTimer>
#include <QVBoxLayout>
#include <cmath>

namespace tmsarch::ui {
namespace {

// The study reports "verify" for valve placement plus verification.
QString stageTitle(const QString& stage) {
  if (stage == QLatin1String("enumerate")) return QObject::tr("Enumerate");
  if (stage == QLatin1String("verify") || stage == QLatin1String("valves")) return QObject::tr("Valves + verify");
  if (stage == QLatin1String("screen")) return QObject::tr("Screen");
  if (stage == QLatin1String("simulate")) return QObject::tr("Simulate");
  if (stage == QLatin1String("pareto")) return QObject::tr("Pareto");
  if (stage == QLatin1String("robust")) return QObject::tr("Robust front");
  if (stage == QLatin1String("tune")) return QObject::tr("Tune");
  return stage;
}

QString canonicalStage(const QString& stage) {
  return stage == QLatin1String("valves") ? QStringLiteral("verify") : stage;
}

}  // namespace

StudyProgressPanel::StudyProgressPanel(QWidget* parent)
    : QWidget(parent),
      grid_(new QGridLayout),
      cancel_(new QPushButton(tr("&Cancel"))),
      showResults_(new QPushButton(tr("Show Res&ults"))),
      status_(new QLabel),
      time_(new QLabel),
      tick_(new QTimer(this)) {
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(grid_);
  layout->addWidget(time_);
  tick_->setInterval(1000);
  connect(tick_, &QTimer::timeout, this, &StudyProgressPanel::updateTime);
  auto* bottom = new QHBoxLayout;
  status_->setWordWrap(true);
  bottom->addWidget(status_, 1);
  bottom->addWidget(showResults_);
  bottom->addWidget(cancel_);
  showResults_->setToolTip(tr("Go to the Results tab (Ctrl+5)"));
  showResults_->hide();
  connect(showResults_, &QPushButton::clicked, this, &StudyProgressPanel::showResultsRequested);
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
  bar->setFormat(QString());  // an idle bar is empty, not "0 / 1"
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
    bar->setFormat(QString());
    details_[stage]->clear();
  }
  if (!running_) clock_.invalidate();
  updateTime();
}

void StudyProgressPanel::setStageProgress(const QString& rawStage, qint64 done, qint64 total, const QString& detail) {
  const QString stage = canonicalStage(rawStage);
  QProgressBar* bar = ensureBar(stage);
  // QProgressBar is int-based; counts this large are only states of an
  // exhaustive search, shown in thousands.
  const bool thousands = total > 1'000'000'000 || done > 1'000'000'000;
  const qint64 scale = thousands ? 1000 : 1;
  bar->setFormat(QStringLiteral("%v / %m"));
  if (total > 0) {
    bar->setRange(0, static_cast<int>(total / scale));
    bar->setValue(static_cast<int>(std::min(done, total) / scale));
  } else {
    bar->setRange(0, 0);  // unknown total: busy indicator
  }
  details_[stage]->setText(detail);
  const bool simulating = stage == QLatin1String("screen") || stage == QLatin1String("simulate") ||
                          stage == QLatin1String("robust") || stage == QLatin1String("tune");
  if (simulating && running_ && total > 0) {
    // Each simulating stage has its own pace (the robust front runs only the
    // objective scenarios): a new one is timed from its own start.
    if (stage != timedStage_) {
      timedStage_ = stage;
      simulateStart_ms_ = clock_.elapsed();
    }
    simulateFraction_ = static_cast<double>(std::min(done, total)) / static_cast<double>(total);
  }
  if (running_) updateTime();
}

void StudyProgressPanel::offerResults(bool offer) {
  showResults_->setVisible(offer);
  if (offer) showResults_->setDefault(true);
}

void StudyProgressPanel::setRunning(bool running) {
  cancel_->setEnabled(running);
  if (running) showResults_->hide();
  if (running && !running_) {
    clock_.start();
    timedStage_.clear();
    simulateStart_ms_ = -1;
    simulateFraction_ = 0;
    tick_->start();
  }
  if (!running && running_) tick_->stop();
  running_ = running;
  updateTime();
}

QString StudyProgressPanel::formatDuration(qint64 seconds) {
  const qint64 h = seconds / 3600, m = seconds / 60 % 60, s = seconds % 60;
  return h > 0 ? QStringLiteral("%1:%2:%3").arg(h).arg(m, 2, 10, QChar('0')).arg(s, 2, 10, QChar('0'))
               : QStringLiteral("%1:%2").arg(m).arg(s, 2, 10, QChar('0'));
}

void StudyProgressPanel::updateTime() {
  if (!clock_.isValid()) {
    time_->clear();
    return;
  }
  const qint64 elapsed_ms = clock_.elapsed();
  const QString elapsed = formatDuration(elapsed_ms / 1000);
  if (!running_) {
    time_->setText(tr("Took %1").arg(elapsed));
    return;
  }
  // The simulation is nearly all of a study's time: extrapolate the pace of
  // the simulating stage that runs.
  QString remaining = tr("estimating the time left once the simulation has started…");
  if (simulateStart_ms_ >= 0 && simulateFraction_ > 0.02) {
    const double spent_ms = static_cast<double>(elapsed_ms - simulateStart_ms_);
    const double left_s = spent_ms * (1 - simulateFraction_) / simulateFraction_ / 1000.0;
    remaining = tr("about %1 left").arg(formatDuration(static_cast<qint64>(std::ceil(left_s))));
    // The robust front follows the simulation and is timed once it starts.
    // The screen is followed by the full suite of its best: its time left is
    // its own, and says so.
    if (timedStage_ == QLatin1String("robust")) remaining += tr(" in the robust front");
    if (timedStage_ == QLatin1String("tune")) remaining += tr(" in the tuning");
    if (timedStage_ == QLatin1String("screen")) remaining += tr(" in the screening");
  }
  time_->setText(tr("Elapsed %1 — %2").arg(elapsed, remaining));
}

QString StudyProgressPanel::timeText() const {
  return time_->text();
}

void StudyProgressPanel::setStatus(const QString& text) {
  status_->setText(text);
}

QProgressBar* StudyProgressPanel::bar(const QString& stage) const {
  auto it = bars_.find(canonicalStage(stage));
  return it == bars_.end() ? nullptr : it->second;
}

QString StudyProgressPanel::detail(const QString& stage) const {
  auto it = details_.find(canonicalStage(stage));
  return it == details_.end() ? QString() : it->second->text();
}

QString StudyProgressPanel::status() const {
  return status_->text();
}

}  // namespace tmsarch::ui
