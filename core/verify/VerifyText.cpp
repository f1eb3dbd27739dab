#include "core/verify/VerifyText.h"

namespace tmsarch {

std::string componentText(const Project& project, int component) {
  if (component < 0 || component >= static_cast<int>(project.components.size())) return "none";
  return project.components[component].id;
}

std::string groupText(const Project& project, const std::vector<int>& components) {
  std::string out = "{";
  for (std::size_t k = 0; k < components.size(); ++k) {
    if (k) out += ",";
    out += componentText(project, components[k]);
  }
  out += "}";
  return out;
}

}  // namespace tmsarch
