#pragma once

#include <QString>

#include "core/study/StudyMetrics.h"

namespace tmsarch::ui {

// A metric's label as the GUI shows it (without the paper's equation
// numbers), without and with its unit: "weighted energy, all scenarios [kWh]".
QString metricName(StudyMetric metric);
QString metricNameWithUnit(StudyMetric metric);
// Four significant digits, no exponent for the magnitudes of the metrics.
QString metricNumber(double value);

}  // namespace tmsarch::ui
