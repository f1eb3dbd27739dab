#include "core/study/Confusion.h"

namespace tmsarch {

void Confusion::add(bool predicted, bool actual) {
  if (predicted && actual) ++truePositive;
  if (predicted && !actual) ++falsePositive;
  if (!predicted && !actual) ++trueNegative;
  if (!predicted && actual) ++falseNegative;
}

double Confusion::accuracy() const {
  return total() == 0 ? 0 : static_cast<double>(truePositive + trueNegative) / total();
}

double Confusion::balancedAccuracy() const {
  const int in = truePositive + falseNegative, out = trueNegative + falsePositive;
  if (in == 0 || out == 0) return accuracy();
  return 0.5 * (static_cast<double>(truePositive) / in + static_cast<double>(trueNegative) / out);
}

}  // namespace tmsarch
