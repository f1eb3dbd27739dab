#pragma once

#include <string>
#include <string_view>

namespace tmsarch {

// Appends `item` to a separated list, the separator only between items.
inline void appendItem(std::string& list, std::string_view separator, std::string_view item) {
  if (!list.empty()) list.append(separator);
  list.append(item);
}

}  // namespace tmsarch
