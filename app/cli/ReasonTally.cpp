#include "app/cli/ReasonTally.h"

#include <algorithm>
#include <cctype>
#include <ostream>

namespace tmsarch::cli {

std::string ReasonTally::kindOf(const std::string& reason) {
  std::string out;
  int depth = 0;
  for (std::size_t i = 0; i < reason.size();) {
    const char c = reason[i];
    depth += c == '(';
    depth -= c == ')' && depth > 0;
    const bool sign =
        (c == '-' || c == '+') && i + 1 < reason.size() && std::isdigit(static_cast<unsigned char>(reason[i + 1]));
    const char before = i == 0 ? ' ' : reason[i - 1];
    const bool glued = std::isalnum(static_cast<unsigned char>(before)) || before == '-' || before == '_' ||
                       before == '.';  // part of a name such as "arch-004" or "BAT2"
    const bool startsNumber = depth > 0 && (std::isdigit(static_cast<unsigned char>(c)) || sign) && !glued;
    if (!startsNumber) {
      out += c;
      ++i;
      continue;
    }
    // A measured value: sign, digits, decimals, exponent.
    i += sign;
    while (i < reason.size() && (std::isdigit(static_cast<unsigned char>(reason[i])) || reason[i] == '.')) ++i;
    if (i + 1 < reason.size() && (reason[i] == 'e' || reason[i] == 'E') &&
        (std::isdigit(static_cast<unsigned char>(reason[i + 1])) || reason[i + 1] == '-' || reason[i + 1] == '+')) {
      i += 2;
      while (i < reason.size() && std::isdigit(static_cast<unsigned char>(reason[i]))) ++i;
    }
    out += "...";
  }
  return out;
}

void ReasonTally::add(const std::string& reason, const std::string& where) {
  auto [it, inserted] = counts_.try_emplace(kindOf(reason));
  if (inserted) {
    it->second.example = where;
    it->second.firstSeen = counts_.size();
  }
  it->second.count++;
  total_++;
}

void ReasonTally::print(std::ostream& err, const std::string& heading, std::size_t limit) const {
  if (counts_.empty()) return;
  std::vector<std::pair<const std::string*, const Entry*>> order;
  for (const auto& [reason, entry] : counts_) order.emplace_back(&reason, &entry);
  std::stable_sort(order.begin(), order.end(), [](const auto& a, const auto& b) {
    return a.second->count != b.second->count ? a.second->count > b.second->count
                                              : a.second->firstSeen < b.second->firstSeen;
  });
  err << heading << " (" << total_ << "):\n";
  for (std::size_t i = 0; i < order.size() && i < limit; ++i) {
    err << "  " << order[i].second->count << "x  " << *order[i].first;
    if (!order[i].second->example.empty()) err << "  (e.g. " << order[i].second->example << ")";
    err << "\n";
  }
  if (order.size() > limit) err << "  ... and " << order.size() - limit << " more reasons\n";
}

}  // namespace tmsarch::cli
