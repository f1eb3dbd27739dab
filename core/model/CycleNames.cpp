#include "core/model/CycleNames.h"

#include <cctype>

#include "core/model/JsonReader.h"

namespace tmsarch {
namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

}  // namespace

const std::vector<std::string>& builtInCycleNames() {
  static const std::vector<std::string> names{"default", "UDDS", "HWFET", "US06", "WLTC3b"};
  return names;
}

std::optional<std::string> canonicalCycleName(std::string_view cycle) {
  const std::string key = lower(cycle);
  for (const std::string& name : builtInCycleNames())
    if (lower(name) == key) return name;
  return std::nullopt;
}

bool isBareCycleWord(std::string_view cycle) {
  return !cycle.empty() && cycle.find_first_of("/\\.") == std::string_view::npos;
}

std::string unknownCycleNameFix(std::string_view cycle) {
  // Compare lower-cased, as names match, and answer with the canonical spelling.
  std::vector<std::string> lowered;
  for (const std::string& name : builtInCycleNames()) lowered.push_back(lower(name));
  const std::string guess = JsonReader::closestMatch(lower(cycle), lowered);
  std::string known;
  for (const std::string& name : builtInCycleNames()) known += (known.empty() ? "" : ", ") + name;
  std::string fix;
  if (!guess.empty()) fix = "did you mean \"" + *canonicalCycleName(guess) + "\"? ";
  return fix + "use a built-in cycle (" + known +
         ", any case) or the path of a cycle file with its extension, e.g. \"cycles/" + JsonReader::printable(cycle) +
         ".csv\"";
}

}  // namespace tmsarch
