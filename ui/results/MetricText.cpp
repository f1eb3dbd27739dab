#include "ui/results/MetricText.h"

#include <QRegularExpression>
#include <cmath>

namespace tmsarch::ui {

QString metricName(StudyMetric metric) {
  const std::string_view label = metricLabel(metric);
  QString text = QString::fromUtf8(label.data(), static_cast<qsizetype>(label.size()));
  // The GUI does not send the user to the paper's equations.
  static const QRegularExpression equation(QStringLiteral(R"(\s*\(Eq\.\s*\d+\))"));
  text.remove(equation);
  return text;
}

QString metricNameWithUnit(StudyMetric metric) {
  const std::string_view unit = metricUnit(metric);
  QString text = metricName(metric);
  if (!unit.empty())
    text += QStringLiteral(" [%1]").arg(QString::fromUtf8(unit.data(), static_cast<qsizetype>(unit.size())));
  return text;
}

QString metricNumber(double value) {
  // Times reach thousands of seconds: whole numbers there, never 1.8e+03.
  if (std::abs(value) >= 1000) return QString::number(value, 'f', 0);
  return QString::number(value, 'g', 4);
}

}  // namespace tmsarch::ui
