#include "ui/scenarios/DriveCyclePreview.h"

#include <qcustomplot.h>
#include <QLabel>
#include <QVBoxLayout>

#include "core/sim/DriveCycle.h"

namespace tmsarch::ui {

DriveCyclePreview::DriveCyclePreview(QWidget* parent) : QWidget(parent), plot_(new QCustomPlot), stats_(new QLabel) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  plot_->addGraph();
  plot_->graph(0)->setPen(QPen(QColor(0x21, 0x66, 0xac), 1.5));
  plot_->xAxis->setLabel(tr("time [s]"));
  plot_->yAxis->setLabel(tr("speed [km/h]"));
  plot_->setMinimumHeight(180);
  plot_->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
  stats_->setWordWrap(true);
  stats_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(plot_, 1);
  layout->addWidget(stats_);
}

void DriveCyclePreview::showCycle(const DriveCycle& cycle) {
  QVector<double> t, v;
  t.reserve(static_cast<qsizetype>(cycle.time_s.size()));
  v.reserve(static_cast<qsizetype>(cycle.time_s.size()));
  for (std::size_t i = 0; i < cycle.time_s.size(); ++i) {
    t.push_back(cycle.time_s[i]);
    v.push_back(cycle.speed_mps[i] * 3.6);
  }
  plot_->graph(0)->setData(t, v, true);
  plot_->rescaleAxes();
  plot_->yAxis->setRangeLower(0);
  plot_->replot();
  const DriveCycleStats s = cycleStats(cycle);
  QString text = tr("<b>%1</b>: %2 s, %3 km, mean %4 km/h, max %5 km/h, max accel. %6 m/s², %7 stops")
                     .arg(QString::fromStdString(cycle.name).toHtmlEscaped())
                     .arg(s.duration_s, 0, 'f', 0)
                     .arg(s.distance_km, 0, 'f', 1)
                     .arg(s.meanSpeed_kmh, 0, 'f', 1)
                     .arg(s.maxSpeed_kmh, 0, 'f', 1)
                     .arg(s.maxAcceleration_mps2, 0, 'f', 2)
                     .arg(s.stops);
  if (cycle.standIn)
    text +=
        tr("<br><i>Built-in stand-in made to US06's published statistics; import the official EPA US06 "
           "schedule for studies.</i>");
  stats_->setText(text);
}

void DriveCyclePreview::showMessage(const QString& message) {
  plot_->graph(0)->data()->clear();
  plot_->replot();
  stats_->setText(message);
}

QString DriveCyclePreview::statsText() const {
  return stats_->text();
}

}  // namespace tmsarch::ui
