// Reading project files of earlier schema versions (docs/file-formats.md).
// Each step rewrites the document of one version into the next one, so a
// file of any supported version passes through every later step. A step maps
// a key of a replaced model to its counterpart where the physics gives one
// and otherwise drops it; either way it leaves a warning that names the key,
// its value and the value used instead, so nothing is lost silently.

#include "core/model/ProjectMigration.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <nlohmann/json.hpp>

#include "core/model/ComponentKinds.h"
#include "core/model/JsonReader.h"
#include "core/model/Project.h"

namespace tmsarch {

bool ProjectMigration::migrated() const {
  return fromVersion != Project::kSchemaVersion;
}

namespace {

using nlohmann::json;

const char* const kSaveFix =
    "check the value; saving the project (or tmsarch-cli validate --upgrade FILE --out NEW) writes it in the current "
    "schema version";

std::string number(double v) {
  return JsonReader::formatNumber(v);
}

class Step {
 public:
  Step(std::string file, int from, std::vector<Diagnostic>& out) : file_(std::move(file)), from_(from), out_(out) {}

  void warn(const std::string& where, const std::string& message) {
    out_.push_back(Diagnostic{file_, where, "schema version " + std::to_string(from_) + ": " + message, kSaveFix});
  }

  // The number at obj[key], when there is one: a value of the wrong type is
  // left in place for the reader to report at its pointer.
  static std::optional<double> numberAt(const json& obj, const char* key) {
    auto it = obj.find(key);
    if (it == obj.end() || !it->is_number()) return std::nullopt;
    const double v = it->get<double>();
    return std::isfinite(v) ? std::optional<double>(v) : std::nullopt;
  }

  // old key -> new key, value unchanged. A file that already holds the new
  // key keeps its value and the old one is dropped (and said so).
  void rename(json& obj, const std::string& ptr, const char* from, const char* to, const std::string& why) {
    auto it = obj.find(from);
    if (it == obj.end()) return;
    if (obj.contains(to)) {
      warn(ptr + "/" + from, std::string("\"") + from + "\" was renamed \"" + to + "\", which the file also gives; " +
                                 "its value " + it->dump() + " was dropped and \"" + to + "\" = " + obj[to].dump() +
                                 " is used");
    } else {
      warn(ptr + "/" + from,
           std::string("\"") + from + "\" = " + it->dump() + " is now \"" + to + "\" (same value; " + why + ")");
      obj[to] = *it;
    }
    obj.erase(from);
  }

  // A key without a counterpart: dropped, with what is used instead.
  void drop(json& obj, const std::string& ptr, const char* key, const std::string& instead) {
    auto it = obj.find(key);
    if (it == obj.end()) return;
    warn(ptr + "/" + key, std::string("\"") + key + "\" = " + it->dump() +
                              " belongs to a model that was replaced and has no counterpart; it was dropped, " +
                              instead);
    obj.erase(key);
  }

 private:
  std::string file_;
  int from_;
  std::vector<Diagnostic>& out_;
};

double kindDefault(ComponentKind kind, const char* name) {
  const ParameterSpec* spec = findKindParameter(kind, name);
  return spec ? spec->defaultValue : 0.0;
}

// Version 1 -> 2: the device models of commit 1124705 ("Simulation with
// physics that tells architectures apart"). Files written after that commit
// but before version 2 still said version 1 and already use the new keys;
// they pass through unchanged.
void battery1to2(Step& s, json& params, const std::string& ptr) {
  auto it = params.find("thermal_mass_J_per_K");
  if (it == params.end()) return;
  // The pack's heat capacity became mass x specific heat: the mass that
  // gives the same heat capacity at the given (or default) specific heat.
  const auto capacity = Step::numberAt(params, "thermal_mass_J_per_K");
  if (!capacity || params.contains("pack_mass_kg")) {
    s.drop(params, ptr, "thermal_mass_J_per_K",
           "the pack's heat capacity is pack_mass_kg x specific_heat_J_per_kgK as given");
    return;
  }
  const double cp = Step::numberAt(params, "specific_heat_J_per_kgK")
                        .value_or(kindDefault(ComponentKind::Battery, "specific_heat_J_per_kgK"));
  const double mass = cp > 0 ? *capacity / cp : *capacity;
  s.warn(ptr + "/thermal_mass_J_per_K",
         "\"thermal_mass_J_per_K\" = " + number(*capacity) + " J/K is now \"pack_mass_kg\" = " + number(mass) +
             " kg (the same heat capacity: thermal mass / specific_heat_J_per_kgK " + number(cp) + " J/(kg K))");
  params["pack_mass_kg"] = mass;
  params.erase("thermal_mass_J_per_K");
}

void radiator1to2(Step& s, json& params, const std::string& ptr, double airDensity) {
  const bool hasStill = params.contains("ua_standstill_W_per_K");
  const bool hasFast = params.contains("ua_120kmh_W_per_K");
  if (!hasStill && !hasFast) return;
  // Version 1: UA = UA_0 + (UA_120 - UA_0) v / (120 km/h). Version 2: air
  // flow sqrt(fan^2 + (rho A v)^2), UA = UA_nom (air / air_nom)^n. With
  // air_nom = the fan's flow, UA_nom is UA_0 at standstill, and the ram area
  // A that gives UA_120 at 120 km/h is fan sqrt((UA_120/UA_0)^(2/n) - 1) /
  // (rho v). Both laws then agree at 0 and 120 km/h.
  const auto still = Step::numberAt(params, "ua_standstill_W_per_K");
  const auto fast = Step::numberAt(params, "ua_120kmh_W_per_K");
  const bool newKeys = params.contains("ua_nominal_W_per_K") || params.contains("ram_area_m2");
  if (!still || !fast || newKeys || *still <= 0) {
    s.drop(params, ptr, "ua_standstill_W_per_K",
           "ua_nominal_W_per_K = " +
               number(Step::numberAt(params, "ua_nominal_W_per_K")
                          .value_or(kindDefault(ComponentKind::Radiator, "ua_nominal_W_per_K"))) +
               " W/K is used");
    s.drop(
        params, ptr, "ua_120kmh_W_per_K",
        "ram_area_m2 = " +
            number(
                Step::numberAt(params, "ram_area_m2").value_or(kindDefault(ComponentKind::Radiator, "ram_area_m2"))) +
            " m2 is used");
    return;
  }
  const double fan =
      Step::numberAt(params, "fan_air_kg_per_s").value_or(kindDefault(ComponentKind::Radiator, "fan_air_kg_per_s"));
  const double n =
      Step::numberAt(params, "ua_air_exponent").value_or(kindDefault(ComponentKind::Radiator, "ua_air_exponent"));
  constexpr double kReference_mps = 120.0 / 3.6;
  const double ratio = *fast / *still;
  double area = 0;
  if (ratio > 1 && n > 0 && airDensity > 0)
    area = fan * std::sqrt(std::pow(ratio, 2.0 / n) - 1.0) / (airDensity * kReference_mps);
  s.warn(ptr + "/ua_standstill_W_per_K", "\"ua_standstill_W_per_K\" = " + number(*still) +
                                             " W/K is now \"ua_nominal_W_per_K\" = " + number(*still) +
                                             " W/K at \"air_nominal_kg_per_s\" = " + number(fan) +
                                             " kg/s, the fan's air flow (the same UA at standstill)");
  s.warn(ptr + "/ua_120kmh_W_per_K",
         "\"ua_120kmh_W_per_K\" = " + number(*fast) + " W/K is now \"ram_area_m2\" = " + number(area) +
             " m2, the ram-air area that gives that UA at 120 km/h with \"ua_air_exponent\" " + number(n) +
             " and air at " + number(airDensity) + " kg/m3" + (ratio > 1 ? "" : " (no rise with speed: no ram air)"));
  params["ua_nominal_W_per_K"] = *still;
  params["air_nominal_kg_per_s"] = fan;
  params["ram_area_m2"] = area;
  params.erase("ua_standstill_W_per_K");
  params.erase("ua_120kmh_W_per_K");
}

void components1to2(Step& s, json& root) {
  auto comps = root.find("components");
  if (comps == root.end() || !comps->is_array()) return;
  double airDensity = VehicleParameters{}.air_density_kg_per_m3;
  if (auto p = root.find("parameters"); p != root.end() && p->is_object())
    if (auto v = p->find("vehicle"); v != p->end() && v->is_object())
      airDensity = Step::numberAt(*v, "air_density_kg_per_m3").value_or(airDensity);
  for (std::size_t i = 0; i < comps->size(); ++i) {
    json& c = (*comps)[i];
    if (!c.is_object() || !c.contains("kind") || !c["kind"].is_string()) continue;
    auto params = c.find("params");
    if (params == c.end() || !params->is_object()) continue;
    const std::string ptr = "/components/" + std::to_string(i) + "/params";
    const std::string kind = c["kind"].get<std::string>();
    if (kind == "battery") battery1to2(s, *params, ptr);
    if (kind == "radiator") radiator1to2(s, *params, ptr, airDensity);
  }
}

void parameters1to2(Step& s, json& root) {
  auto p = root.find("parameters");
  if (p == root.end() || !p->is_object()) return;
  if (auto hp = p->find("heat_pump"); hp != p->end() && hp->is_object()) {
    const std::string ptr = "/parameters/heat_pump";
    const HeatPumpParameters d;
    // Version 1 added fixed approach temperatures to the coolant inflows;
    // version 2 solves T_c and T_e from the exchangers' refrigerant UA.
    const std::string ua =
        "the condensing and evaporating temperatures follow from each condenser's and chiller's "
        "refrigerant_ua_W_per_K (default " +
        number(kindDefault(ComponentKind::Condenser, "refrigerant_ua_W_per_K")) + " W/K)";
    s.drop(*hp, ptr, "condenser_approach_K", ua);
    s.drop(*hp, ptr, "evaporator_approach_K", ua);
    s.drop(*hp, ptr, "max_cop",
           "the COP is no longer capped: the smallest lift min_lift_K = " +
               number(Step::numberAt(*hp, "min_lift_K").value_or(d.min_lift_K)) + " K bounds it");
    // The efficiency keeps its value; its upper bound fell from 1 to 0.99
    // (a compressor that reaches Carnot divides by a zero lift).
    if (auto eta = Step::numberAt(*hp, "second_law_efficiency"); eta && *eta > 0.99) {
      s.warn(ptr + "/second_law_efficiency", "\"second_law_efficiency\" = " + number(*eta) +
                                                 " is above the 0.99 the compressor model allows; 0.99 is used");
      (*hp)["second_law_efficiency"] = 0.99;
    }
  }
  if (auto c = p->find("control"); c != p->end() && c->is_object()) {
    const std::string ptr = "/parameters/control";
    const std::string pi =
        "the battery-supply PI now runs in every mode that heats or cools the pack actively, not "
        "only while charging";
    s.rename(*c, ptr, "charge_kp_per_K", "battery_kp_per_K", pi);
    s.rename(*c, ptr, "charge_ti_s", "battery_ti_s", pi);
    s.rename(
        *c, ptr, "charge_supply_C", "battery_heat_supply_C",
        "the supply target when the pack is heated; battery_cool_supply_C = " +
            number(Step::numberAt(*c, "battery_cool_supply_C").value_or(ControlParameters{}.battery_cool_supply_C)) +
            " degC is the target when it is cooled");
  }
}

void migrate1to2(Step& s, json& root) {
  components1to2(s, root);
  parameters1to2(s, root);
}

// Version 2 -> 3: the compressor's single second-law efficiency became an
// isentropic efficiency over the pressure ratio with R1234yf's isentropic
// work (docs/method.md#heat-pump). The COP scales with the isentropic
// efficiency at every lift, so a file's departure from the old default
// (0.40) carries over as the same ratio on the new peak efficiency; the
// old default itself maps onto the new defaults.
void parameters2to3(Step& s, json& root) {
  auto p = root.find("parameters");
  if (p == root.end() || !p->is_object()) return;
  auto hp = p->find("heat_pump");
  if (hp == p->end() || !hp->is_object()) return;
  const std::string ptr = "/parameters/heat_pump";
  constexpr double kOldDefault = 0.40;
  const HeatPumpParameters d;
  const auto eta = Step::numberAt(*hp, "second_law_efficiency");
  if (!eta || hp->contains("isentropic_efficiency") || *eta <= 0) {
    s.drop(*hp, ptr, "second_law_efficiency",
           "the compressor work follows from R1234yf's isentropic rise over isentropic_efficiency = " +
               number(Step::numberAt(*hp, "isentropic_efficiency").value_or(d.isentropic_efficiency)) +
               " at the best pressure ratio");
    return;
  }
  const double peak = std::min(1.0, d.isentropic_efficiency * *eta / kOldDefault);
  s.warn(ptr + "/second_law_efficiency",
         "\"second_law_efficiency\" = " + number(*eta) + " is now \"isentropic_efficiency\" = " + number(peak) +
             " (the compressor work follows from R1234yf's isentropic rise; the file's efficiency over the former "
             "default " +
             number(kOldDefault) + " scales the default peak " + number(d.isentropic_efficiency) + ")");
  (*hp)["isentropic_efficiency"] = peak;
  hp->erase("second_law_efficiency");
}

}  // namespace

ProjectMigration migrateProjectDocument(json& root, const std::string& file) {
  ProjectMigration out;
  out.fromVersion = Project::kSchemaVersion;
  if (!root.is_object()) return out;
  // Another kind of file is the reader's to name; its version means nothing here.
  if (auto f = root.find("format"); f != root.end() && (!f->is_string() || f->get<std::string>() != "tmsarch-project"))
    return out;
  auto v = root.find("schema_version");
  if (v == root.end() || !v->is_number_integer()) return out;  // the reader reports it
  const std::int64_t version = v->get<std::int64_t>();
  const std::string range =
      std::to_string(kOldestProjectSchemaVersion) + " to " + std::to_string(Project::kSchemaVersion);
  if (version > Project::kSchemaVersion)
    throw InputError(Diagnostic{
        file, "/schema_version",
        "schema version " + std::to_string(version) + " is not supported: the file was written by a newer tmsarch",
        "this version of tmsarch reads schema versions " + range + "; open the file with a newer tmsarch"});
  if (version < kOldestProjectSchemaVersion)
    throw InputError(Diagnostic{
        file, "/schema_version", "schema version " + std::to_string(version) + " is not supported",
        "this version of tmsarch reads schema versions " + range + "; give the version the file was written in"});
  out.fromVersion = static_cast<int>(version);
  if (version < 2) {
    Step step(file, 1, out.warnings);
    migrate1to2(step, root);
  }
  if (version < 3) {
    Step step(file, 2, out.warnings);
    parameters2to3(step, root);
  }
  root["schema_version"] = Project::kSchemaVersion;
  return out;
}

}  // namespace tmsarch
