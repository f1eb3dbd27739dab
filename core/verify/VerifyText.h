#pragma once

#include <string>
#include <vector>

#include "core/model/Project.h"

namespace tmsarch {

// "{LCC,CAB}" from component indices.
std::string groupText(const Project& project, const std::vector<int>& components);
// "LCC", or "none" for an index out of range.
std::string componentText(const Project& project, int component);

}  // namespace tmsarch
