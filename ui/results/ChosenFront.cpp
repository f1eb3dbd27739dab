#include "ui/results/ChosenFront.h"

#include "ui/study/StudyResults.h"

namespace tmsarch::ui {

ChosenFront::ChosenFront(StudyResults* results, QObject* parent)
    : QObject(parent), results_(results), axes_(defaultFrontAxes()) {
  auto outdated = [this] { stale_ = true; };
  connect(results_, &StudyResults::reset, this, outdated);
  connect(results_, &StudyResults::architectureAdded, this, outdated);
}

void ChosenFront::setAxes(std::vector<StudyMetric> axes) {
  if (axes == axes_) return;
  axes_ = std::move(axes);
  stale_ = true;
  emit axesChanged();
}

const std::vector<bool>& ChosenFront::members() const {
  if (stale_) {
    members_ = axes_.size() >= 2 ? paretoFrontOverN(results_->project(), results_->architectures(), axes_)
                                 : std::vector<bool>(results_->architectures().size(), false);
    stale_ = false;
  }
  return members_;
}

bool ChosenFront::isMember(int row) const {
  const std::vector<bool>& m = members();
  return row >= 0 && static_cast<std::size_t>(row) < m.size() && m[static_cast<std::size_t>(row)];
}

std::vector<int> ChosenFront::memberRows() const {
  std::vector<int> rows;
  const std::vector<bool>& m = members();
  for (std::size_t r = 0; r < m.size(); ++r)
    if (m[r]) rows.push_back(static_cast<int>(r));
  return rows;
}

}  // namespace tmsarch::ui
