#pragma once

#include <string>

#include "core/model/Architecture.h"
#include "core/model/Project.h"

namespace tmsarch {

// "BAT+DT+RAD2": the components a mode's group serves, by id, as the
// exports name a group ("?" for an index outside the project).
inline std::string groupComponentSet(const Project& project, const GroupRouting& group) {
  std::string text;
  for (int c : group.components) {
    if (!text.empty()) text += '+';
    text += c >= 0 && c < static_cast<int>(project.components.size()) ? project.components[c].id : "?";
  }
  return text;
}

}  // namespace tmsarch
