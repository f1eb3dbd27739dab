#pragma once

#include <QColor>
#include <optional>
#include <utility>
#include <vector>

class QCustomPlot;
class QCPItemLine;
class QCPItemTracer;

namespace tmsarch::ui {

// The robust front on the Pareto chart (docs/method.md#robust-front): for
// every architecture with parameter samples, a vertical bar from the 5th to
// the 95th percentile of its objective and a disc over its point whose
// opacity is its probability of being on the front (transparent at 0, opaque
// at 1). Drawn only while the vertical axis shows the objective, the metric
// the samples are of.
class ParetoRobustnessOverlay {
 public:
  struct Mark {
    int row;
    double x, y;     // the point's nominal position
    double p5, p95;  // objective percentiles over the samples
    double probability;
  };

  explicit ParetoRobustnessOverlay(QCustomPlot* plot) : plot_(plot) {}
  void show(const std::vector<Mark>& marks);
  void clear();
  // The bar's (lower, upper) objective and the disc's alpha (0-255) of a row;
  // nullopt when the row has no mark.
  std::optional<std::pair<double, double>> barRange(int row) const;
  std::optional<int> discAlpha(int row) const;

 private:
  struct Drawn {
    int row;
    QCPItemLine* bar;
    QCPItemTracer* disc;
  };
  QCustomPlot* plot_;
  std::vector<Drawn> drawn_;
};

}  // namespace tmsarch::ui
