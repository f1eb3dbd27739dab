#include "core/model/StudySettings.h"

#include "core/model/ProjectSchema.h"

namespace tmsarch {

// The names are the project file's (model/ProjectSchema.h).
std::string_view policyName(BranchPolicy policy) {
  return schema::nameOf(schema::kPolicies, int(policy));
}

std::optional<BranchPolicy> policyFromName(std::string_view name) {
  for (const auto& e : schema::kPolicies)
    if (name == e.name) return static_cast<BranchPolicy>(e.value);
  return std::nullopt;
}

}  // namespace tmsarch
