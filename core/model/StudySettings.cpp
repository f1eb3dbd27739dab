#include "model/StudySettings.h"

namespace tmsarch {

std::string_view policyName(BranchPolicy policy) {
  switch (policy) {
    case BranchPolicy::First: return "first";
    case BranchPolicy::Random: return "random";
    case BranchPolicy::All: return "all";
  }
  return "?";
}

std::optional<BranchPolicy> policyFromName(std::string_view name) {
  if (name == "first") return BranchPolicy::First;
  if (name == "random") return BranchPolicy::Random;
  if (name == "all") return BranchPolicy::All;
  return std::nullopt;
}

}  // namespace tmsarch
