#include "ui/results/MetricBrushes.h"

#include <QStringList>
#include <algorithm>

#include "ui/results/MetricText.h"
#include "ui/study/StudyResults.h"

namespace tmsarch::ui {

MetricBrushes::MetricBrushes(StudyResults* results, QObject* parent) : QObject(parent), results_(results) {}

std::optional<MetricBrushes::Range> MetricBrushes::range(StudyMetric metric) const {
  for (const Range& r : ranges_)
    if (r.metric == metric) return r;
  return std::nullopt;
}

void MetricBrushes::set(StudyMetric metric, double a, double b) {
  std::vector<Range> next = ranges_;
  const Range r{metric, std::min(a, b), std::max(a, b)};
  auto it = std::find_if(next.begin(), next.end(), [&](const Range& x) { return x.metric == metric; });
  if (it != next.end())
    *it = r;
  else
    next.push_back(r);
  replace(std::move(next));
}

void MetricBrushes::clear(StudyMetric metric) {
  std::vector<Range> next = ranges_;
  std::erase_if(next, [&](const Range& x) { return x.metric == metric; });
  replace(std::move(next));
}

void MetricBrushes::clearAll() {
  replace({});
}

bool MetricBrushes::passes(int row) const {
  if (!results_->at(row)) return false;
  for (const Range& r : ranges_) {
    const std::optional<double> v = results_->metric(row, r.metric);
    if (!v || *v < r.min || *v > r.max) return false;
  }
  return true;
}

std::vector<int> MetricBrushes::passingRows() const {
  std::vector<int> rows;
  for (int r = 0; r < results_->count(); ++r)
    if (passes(r)) rows.push_back(r);
  return rows;
}

std::vector<MetricBrush> MetricBrushes::toProject() const {
  std::vector<MetricBrush> out;
  for (const Range& r : ranges_) out.push_back({std::string(metricKey(r.metric)), r.min, r.max});
  return out;
}

void MetricBrushes::setFromProject(const std::vector<MetricBrush>& brushes) {
  std::vector<Range> next;
  for (const MetricBrush& b : brushes) {
    const std::optional<StudyMetric> m = metricFromKey(b.metric);
    if (!m || b.min > b.max) continue;
    if (std::any_of(next.begin(), next.end(), [&](const Range& x) { return x.metric == *m; })) continue;
    next.push_back({*m, b.min, b.max});
  }
  replace(std::move(next));
}

QString MetricBrushes::rangeText(const Range& r) {
  const std::string_view unit = metricUnit(r.metric);
  QString text = QStringLiteral("%1 – %2").arg(metricNumber(r.min), metricNumber(r.max));
  if (!unit.empty()) text += QLatin1Char(' ') + QString::fromUtf8(unit.data(), static_cast<qsizetype>(unit.size()));
  return text;
}

QString MetricBrushes::summary() const {
  QStringList parts;
  for (const Range& r : ranges_) parts << metricName(r.metric) + QLatin1Char(' ') + rangeText(r);
  return parts.join(QStringLiteral("; "));
}

void MetricBrushes::replace(std::vector<Range> ranges) {
  if (ranges == ranges_) return;
  ranges_ = std::move(ranges);
  emit changed();
}

}  // namespace tmsarch::ui
