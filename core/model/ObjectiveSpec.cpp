#include "core/model/ObjectiveSpec.h"

#include "core/model/JsonReader.h"

namespace tmsarch {

ObjectiveSpec paperEq9Objective() {
  ObjectiveSpec spec;
  spec.preset = std::string(kPaperEq9Preset);
  spec.terms = {{"energy_kWh", 1, std::nullopt}, {"t_heat_s", 1, std::nullopt}};
  return spec;
}

ObjectiveSpec equalServiceObjective() {
  ObjectiveSpec spec = paperEq9Objective();
  spec.preset = std::string(kEqualServicePreset);
  spec.terms.push_back({"battery_deficit_Kh", 1, std::nullopt});
  return spec;
}

std::optional<ObjectiveSpec> objectivePreset(std::string_view name) {
  if (name == kPaperEq9Preset) return paperEq9Objective();
  if (name == kEqualServicePreset) return equalServiceObjective();
  return std::nullopt;
}

const std::vector<std::string_view>& objectivePresetNames() {
  static const std::vector<std::string_view> names = {kPaperEq9Preset, kEqualServicePreset};
  return names;
}

std::string objectiveFormula(const ObjectiveSpec& spec, bool (*subtracted)(const std::string& metric)) {
  std::string out;
  for (std::size_t i = 0; i < spec.terms.size(); ++i) {
    const ObjectiveTerm& t = spec.terms[i];
    const bool minus = subtracted && subtracted(t.metric);
    if (i > 0)
      out += minus ? " - " : " + ";
    else if (minus)
      out += "-";
    if (t.weight != 1) out += JsonReader::formatNumber(t.weight) + " x ";
    out += t.metric + "/" + (t.reference ? JsonReader::formatNumber(*t.reference) : std::string("max"));
  }
  return out;
}

}  // namespace tmsarch
