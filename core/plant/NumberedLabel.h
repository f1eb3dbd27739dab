#pragma once

#include <string>

namespace tmsarch {

// "T" + 3 -> "T3", built by appending: GCC 12 warns falsely (-Wrestrict) on
// a string literal + std::string.
inline std::string numberedLabel(const char* prefix, int number) {
  std::string label(prefix);
  label += std::to_string(number);
  return label;
}

}  // namespace tmsarch
