#include "model/ProjectFile.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "model/ComponentKinds.h"
#include "model/JsonReader.h"
#include "model/ModeAnalysis.h"

namespace tmsarch::embedded {
std::string_view defaultProjectJson();
}

namespace tmsarch {
namespace {

using ojson = nlohmann::ordered_json;
constexpr const char* kFormat = "tmsarch-project";

// ---- enum names -------------------------------------------------------------

struct EnumName {
  int value;
  const char* name;
};

constexpr EnumName kSeasons[] = {
    {int(Season::Winter), "winter"}, {int(Season::Summer), "summer"}, {int(Season::Charging), "charging"}};
constexpr EnumName kVehicleStates[] = {{int(VehicleState::Driving), "driving"},
                                       {int(VehicleState::Charging), "charging"}};
constexpr EnumName kCabinNeeds[] = {
    {int(CabinNeed::Heat), "heat"}, {int(CabinNeed::Cool), "cool"}, {int(CabinNeed::Off), "off"}};
constexpr EnumName kActions[] = {
    {int(ThermalAction::HeatActive), "heat-active"}, {int(ThermalAction::HeatPassive), "heat-passive"},
    {int(ThermalAction::CoolActive), "cool-active"}, {int(ThermalAction::CoolPassive), "cool-passive"},
    {int(ThermalAction::Neutral), "neutral"},        {int(ThermalAction::Off), "off"}};
constexpr EnumName kScenarioKinds[] = {{int(Scenario::Kind::Fixed), "fixed"},
                                       {int(Scenario::Kind::Dynamic), "dynamic"}};
constexpr EnumName kPolicies[] = {
    {int(BranchPolicy::First), "first"}, {int(BranchPolicy::Random), "random"}, {int(BranchPolicy::All), "all"}};

template <std::size_t N>
const char* nameOf(const EnumName (&table)[N], int value) {
  for (const auto& e : table)
    if (e.value == value) return e.name;
  return "?";
}

template <typename E, std::size_t N>
E readEnum(JsonReader& r, const nlohmann::json& obj, const std::string& ptr, const char* key,
           const EnumName (&table)[N], E fallback, bool required = true) {
  std::string allowed;
  for (const auto& e : table) allowed += std::string(allowed.empty() ? "" : ", ") + e.name;
  auto s = r.string(obj, ptr, key, required);
  if (!s) return fallback;
  for (const auto& e : table)
    if (*s == e.name) return static_cast<E>(e.value);
  r.error(ptr + "/" + key, "unknown value \"" + *s + "\"", "use one of: " + allowed);
  return fallback;
}

// ---- parameter tables ---------------------------------------------------------
// One row per scalar so that parsing, writing and range checks cannot drift
// apart.

template <typename S>
struct Field {
  const char* key;
  double S::*member;
  double min;
  double max;
};

constexpr double kBig = 1e12;

constexpr Field<VehicleParameters> kVehicleFields[] = {
    {"mass_kg", &VehicleParameters::mass_kg, 1, 1e6},
    {"drag_coefficient", &VehicleParameters::drag_coefficient, 0, 5},
    {"frontal_area_m2", &VehicleParameters::frontal_area_m2, 0, 100},
    {"rolling_resistance", &VehicleParameters::rolling_resistance, 0, 1},
    {"drivetrain_efficiency", &VehicleParameters::drivetrain_efficiency, 0.01, 1},
    {"regen_share", &VehicleParameters::regen_share, 0, 1},
    {"aux_load_W", &VehicleParameters::aux_load_W, 0, 1e6},
    {"air_density_kg_per_m3", &VehicleParameters::air_density_kg_per_m3, 0.1, 10},
};
constexpr Field<CoolantParameters> kCoolantFields[] = {
    {"density_kg_per_m3", &CoolantParameters::density_kg_per_m3, 1, 1e5},
    {"cp_J_per_kgK", &CoolantParameters::cp_J_per_kgK, 1, 1e5},
};
constexpr Field<LineParameters> kLineFields[] = {
    {"bore_mm", &LineParameters::bore_mm, 1, 1000},
    {"length_m", &LineParameters::length_m, 1e-3, 1000},
    {"loss_ua_W_per_K", &LineParameters::loss_ua_W_per_K, 0, 1e4},
    {"friction_factor", &LineParameters::friction_factor, 0, 1},
};
constexpr Field<LossCoefficients> kLossFields[] = {
    {"t_junction", &LossCoefficients::t_junction, 0, 1e3},
    {"cross_junction", &LossCoefficients::cross_junction, 0, 1e3},
    {"open_valve", &LossCoefficients::open_valve, 0, 1e3},
    {"laminar_kPa_per_Lpm", &LossCoefficients::laminar_kPa_per_Lpm, 1e-9, 1e3},
    {"dead_leg_W_per_K", &LossCoefficients::dead_leg_W_per_K, 0, 1e4},
};
constexpr Field<HeatPumpParameters> kHeatPumpFields[] = {
    {"max_power_W", &HeatPumpParameters::max_power_W, 0, 1e6},
    {"second_law_efficiency", &HeatPumpParameters::second_law_efficiency, 0.01, 1},
    {"condenser_approach_K", &HeatPumpParameters::condenser_approach_K, 0, 100},
    {"evaporator_approach_K", &HeatPumpParameters::evaporator_approach_K, 0, 100},
    {"max_cop", &HeatPumpParameters::max_cop, 1, 100},
};
constexpr Field<ControlParameters> kControlFields[] = {
    {"cabin_kp_per_K", &ControlParameters::cabin_kp_per_K, 0, 100},
    {"cabin_ti_s", &ControlParameters::cabin_ti_s, 1e-3, 1e6},
    {"charge_kp_per_K", &ControlParameters::charge_kp_per_K, 0, 100},
    {"charge_ti_s", &ControlParameters::charge_ti_s, 1e-3, 1e6},
    {"charge_supply_C", &ControlParameters::charge_supply_C, -50, 120},
    {"sample_s", &ControlParameters::sample_s, 1e-3, 3600},
    {"hysteresis_K", &ControlParameters::hysteresis_K, 0, 100},
    {"min_dwell_s", &ControlParameters::min_dwell_s, 0, 1e6},
};
constexpr Field<SimulationParameters> kSolverFields[] = {
    {"relative_tolerance", &SimulationParameters::relative_tolerance, 1e-12, 0.1},
    {"absolute_tolerance_K", &SimulationParameters::absolute_tolerance_K, 1e-12, 10},
};

template <typename S, std::size_t N>
void readFields(JsonReader& r, const nlohmann::json& obj, const std::string& ptr, const Field<S> (&fields)[N], S& out,
                std::initializer_list<const char*> extraKeys = {}) {
  std::vector<std::string> known;
  for (const auto& f : fields) known.push_back(f.key);
  for (const char* k : extraKeys) known.push_back(k);
  r.checkKeys(obj, ptr, known);
  for (const auto& f : fields)
    if (auto v = r.number(obj, ptr, f.key, false, f.min, f.max)) out.*f.member = *v;
}

template <typename S, std::size_t N>
ojson writeFields(const Field<S> (&fields)[N], const S& in) {
  ojson o = ojson::object();
  for (const auto& f : fields) o[f.key] = in.*f.member;
  return o;
}

// ---- reading ------------------------------------------------------------------

Band readBand(JsonReader& r, const nlohmann::json& obj, const std::string& ptr, const char* key) {
  Band band;
  if (!obj.contains(key)) return band;
  const auto& b = obj[key];
  const std::string p = ptr + "/" + key;
  if (!b.is_object()) {
    r.error(p, "expected an object {\"min\": ..., \"max\": ...}",
            "give the band's bounds in degC; omit a side to leave it open");
    return band;
  }
  r.checkKeys(b, p, {"min", "max"});
  if (auto v = r.number(b, p, "min", false, -273.15, 1000)) band.lo = *v;
  if (auto v = r.number(b, p, "max", false, -273.15, 1000)) band.hi = *v;
  if (band.lo > band.hi)
    r.error(p, "min " + JsonReader::formatNumber(band.lo) + " is above max " + JsonReader::formatNumber(band.hi),
            "swap the bounds");
  return band;
}

ojson writeBand(const Band& band) {
  ojson o = ojson::object();
  if (std::isfinite(band.lo)) o["min"] = band.lo;
  if (std::isfinite(band.hi)) o["max"] = band.hi;
  return o;
}

void readComponents(JsonReader& r, const nlohmann::json& root, Project& p) {
  const auto* arr = r.array(root, "", "components", true);
  if (!arr) return;
  std::set<std::string> seen;
  for (std::size_t i = 0; i < arr->size(); ++i) {
    const std::string ptr = "/components/" + std::to_string(i);
    const auto& c = (*arr)[i];
    if (!c.is_object()) {
      r.error(ptr, "expected a component object", "write {\"id\": ..., \"kind\": ...}");
      continue;
    }
    r.checkKeys(c, ptr, {"id", "name", "kind", "pump", "params"});
    Component comp;
    comp.id = r.string(c, ptr, "id", true).value_or("");
    comp.name = r.string(c, ptr, "name", false).value_or("");
    if (!comp.id.empty()) {
      if (!seen.insert(comp.id).second)
        r.error(ptr + "/id", "duplicate component id \"" + comp.id + "\"", "give every component a unique id");
      if (comp.id.find_first_of(" \t\n\"") != std::string::npos)
        r.error(ptr + "/id", "component id \"" + comp.id + "\" contains white space or quotes",
                "use letters, digits, '-' or '_'");
    } else if (c.contains("id")) {
      r.error(ptr + "/id", "empty component id", "give the component a short id such as \"BAT\"");
    }
    std::string kinds;
    for (auto k : allKinds()) kinds += std::string(kinds.empty() ? "" : ", ") + std::string(kindName(k));
    if (auto kind = r.string(c, ptr, "kind", true)) {
      if (auto k = kindFromName(*kind))
        comp.kind = *k;
      else
        r.error(ptr + "/kind", "unknown component kind \"" + *kind + "\"", "use one of: " + kinds);
    }
    if (c.contains("pump")) {
      const auto& pj = c["pump"];
      const std::string pp = ptr + "/pump";
      if (!pj.is_object()) {
        r.error(pp, "expected a pump object", "write {\"side\": \"inlet\"} or {\"side\": \"outlet\"}");
      } else {
        r.checkKeys(pj, pp, {"side", "head_kPa", "max_flow_Lpm", "efficiency"});
        PumpSpec pump;
        if (auto side = r.string(pj, pp, "side", true)) {
          if (auto s = pumpSideFromName(*side))
            pump.side = *s;
          else
            r.error(pp + "/side", "unknown pump side \"" + *side + "\"", "use \"inlet\" or \"outlet\"");
        }
        if (auto v = r.number(pj, pp, "head_kPa", false, 1e-3, 1e4)) pump.head_kPa = *v;
        if (auto v = r.number(pj, pp, "max_flow_Lpm", false, 1e-3, 1e4)) pump.max_flow_Lpm = *v;
        if (auto v = r.number(pj, pp, "efficiency", false, 1e-3, 1)) pump.efficiency = *v;
        comp.pump = pump;
      }
    }
    if (c.contains("params")) {
      const auto& pj = c["params"];
      const std::string pp = ptr + "/params";
      if (!pj.is_object()) {
        r.error(pp, "expected an object of named parameters", "write {\"name_unit\": value, ...}");
      } else {
        for (const auto& [key, value] : pj.items()) {
          const auto* spec = findKindParameter(comp.kind, key);
          if (!spec) {
            std::string names;
            for (const auto& s : kindParameters(comp.kind))
              names += std::string(names.empty() ? "" : ", ") + std::string(s.name);
            r.error(pp + "/" + JsonReader::escapePointer(key),
                    "a " + std::string(kindName(comp.kind)) + " has no parameter \"" + key + "\"",
                    "use one of: " + names);
            continue;
          }
          if (auto v = r.number(pj, pp, key.c_str(), true, spec->min, spec->max)) comp.params[key] = *v;
        }
      }
    }
    p.components.push_back(std::move(comp));
  }
}

int readComponentRef(JsonReader& r, const Project& p, const nlohmann::json& obj, const std::string& ptr,
                     const char* key) {
  auto id = r.string(obj, ptr, key, true);
  if (!id) return -1;
  int idx = p.componentIndex(*id);
  if (idx < 0) {
    std::string ids;
    for (const auto& c : p.components) ids += (ids.empty() ? "" : ", ") + c.id;
    r.error(ptr + "/" + key, "unknown component \"" + *id + "\"",
            "use a component of the library (" + ids + ") or add it to /components");
  }
  return idx;
}

void readModes(JsonReader& r, const nlohmann::json& root, Project& p) {
  const auto* arr = r.array(root, "", "modes", true);
  if (!arr) return;
  if (arr->empty()) r.error("/modes", "the project has no operating modes", "add at least one mode");
  std::set<int> numbers;
  for (std::size_t i = 0; i < arr->size(); ++i) {
    const std::string ptr = "/modes/" + std::to_string(i);
    const auto& m = (*arr)[i];
    if (!m.is_object()) {
      r.error(ptr, "expected a mode object", "write {\"number\": ..., \"edges\": [...]}");
      continue;
    }
    r.checkKeys(m, ptr, {"number", "name", "conditions", "edges"});
    Mode mode;
    if (auto v = r.integer(m, ptr, "number", true, 1, 1000000)) {
      mode.number = static_cast<int>(*v);
      if (!numbers.insert(mode.number).second)
        r.error(ptr + "/number", "duplicate mode number " + std::to_string(mode.number),
                "give every mode a unique number");
    }
    mode.name = r.string(m, ptr, "name", false).value_or("");
    if (const auto* cj = r.object(m, ptr, "conditions", true)) {
      const std::string cp = ptr + "/conditions";
      r.checkKeys(*cj, cp,
                  {"season", "vehicle", "ambient_C", "cabin", "cabin_action", "battery_C", "battery_action",
                   "drivetrain_C", "drivetrain_action"});
      auto& k = mode.conditions;
      k.season = readEnum(r, *cj, cp, "season", kSeasons, Season::Winter);
      k.vehicle = readEnum(r, *cj, cp, "vehicle", kVehicleStates, VehicleState::Driving, false);
      k.ambient_C = readBand(r, *cj, cp, "ambient_C");
      k.cabin = readEnum(r, *cj, cp, "cabin", kCabinNeeds, CabinNeed::Off);
      k.cabinAction = readEnum(r, *cj, cp, "cabin_action", kActions, ThermalAction::Neutral, false);
      k.battery_C = readBand(r, *cj, cp, "battery_C");
      k.batteryAction = readEnum(r, *cj, cp, "battery_action", kActions, ThermalAction::Neutral, false);
      k.drivetrain_C = readBand(r, *cj, cp, "drivetrain_C");
      k.drivetrainAction = readEnum(r, *cj, cp, "drivetrain_action", kActions, ThermalAction::Neutral, false);
    }
    if (const auto* ej = r.array(m, ptr, "edges", true)) {
      if (ej->empty())
        r.error(ptr + "/edges", "mode " + std::to_string(mode.number) + " has no heat transfers",
                "add at least one {\"from\": ..., \"to\": ...} or remove the mode");
      for (std::size_t e = 0; e < ej->size(); ++e) {
        const std::string ep = ptr + "/edges/" + std::to_string(e);
        const auto& ed = (*ej)[e];
        if (!ed.is_object()) {
          r.error(ep, "expected a heat transfer {\"from\": A, \"to\": B}", "write the edge as an object");
          continue;
        }
        r.checkKeys(ed, ep, {"from", "to"});
        HeatTransfer h{readComponentRef(r, p, ed, ep, "from"), readComponentRef(r, p, ed, ep, "to")};
        if (h.from >= 0 && h.from == h.to) {
          r.error(ep, "self-loop: heat transfer from " + p.components[h.from].id + " to itself",
                  "a heat transfer joins two different components");
          continue;
        }
        if (h.from < 0 || h.to < 0) {
          mode.edges.push_back({-1, -1});  // keeps edge numbering for later pointers
          continue;
        }
        for (std::size_t prev = 0; prev < mode.edges.size(); ++prev) {
          const auto& o = mode.edges[prev];
          if ((o.from == h.from && o.to == h.to) || (o.from == h.to && o.to == h.from)) {
            r.error(ep,
                    "duplicate heat transfer " + p.components[h.from].id + " -> " + p.components[h.to].id +
                        (o.from == h.from ? "" : " (the reverse of edge " + std::to_string(prev) + ")"),
                    "remove edge " + std::to_string(e) + "; one loop serves both directions");
          }
        }
        mode.edges.push_back(h);
      }
    }
    p.modes.push_back(std::move(mode));
  }
}

void readScenarios(JsonReader& r, const nlohmann::json& root, Project& p) {
  const auto* arr = r.array(root, "", "scenarios", true);
  if (!arr) return;
  std::set<std::string> names;
  for (std::size_t i = 0; i < arr->size(); ++i) {
    const std::string ptr = "/scenarios/" + std::to_string(i);
    const auto& s = (*arr)[i];
    if (!s.is_object()) {
      r.error(ptr, "expected a scenario object", "write {\"name\": ..., \"kind\": ...}");
      continue;
    }
    r.checkKeys(s, ptr,
                {"name", "kind", "mode", "cycle", "duration_s", "ambient_C", "cabin0_C", "battery0_C", "drivetrain0_C",
                 "cabin_setpoint_C", "solar_W", "weight"});
    Scenario sc;
    sc.name = r.string(s, ptr, "name", true).value_or("");
    if (!sc.name.empty() && !names.insert(sc.name).second)
      r.error(ptr + "/name", "duplicate scenario name \"" + sc.name + "\"", "give every scenario a unique name");
    sc.kind = readEnum(r, s, ptr, "kind", kScenarioKinds, Scenario::Kind::Fixed);
    if (sc.kind == Scenario::Kind::Fixed) {
      if (auto v = r.integer(s, ptr, "mode", true, 1, 1000000)) {
        sc.mode = static_cast<int>(*v);
        if (p.modeIndex(sc.mode) < 0)
          r.error(ptr + "/mode",
                  "scenario \"" + sc.name + "\" holds mode " + std::to_string(sc.mode) +
                      ", which the project does not define",
                  "use the number of a mode in /modes");
      }
    } else if (s.contains("mode")) {
      r.error(ptr + "/mode", "a dynamic scenario picks its modes itself", "remove \"mode\" or make the scenario fixed");
    }
    sc.cycle = r.string(s, ptr, "cycle", false).value_or("default");
    if (sc.cycle.empty()) r.error(ptr + "/cycle", "empty drive cycle", "write \"default\" or the path of a cycle file");
    if (auto v = r.number(s, ptr, "duration_s", true, 1, 1e7)) sc.duration_s = *v;
    if (auto v = r.number(s, ptr, "ambient_C", true, -60, 70)) sc.ambient_C = *v;
    if (auto v = r.number(s, ptr, "cabin0_C", true, -60, 90)) sc.cabin0_C = *v;
    if (auto v = r.number(s, ptr, "battery0_C", true, -60, 90)) sc.battery0_C = *v;
    if (auto v = r.number(s, ptr, "drivetrain0_C", true, -60, 200)) sc.drivetrain0_C = *v;
    if (auto v = r.number(s, ptr, "cabin_setpoint_C", false, 0, 40)) sc.cabinSetpoint_C = *v;
    if (auto v = r.number(s, ptr, "solar_W", false, 0, 1e4)) sc.solar_W = *v;
    if (auto v = r.number(s, ptr, "weight", false, 0, 1e6)) sc.weight = *v;
    p.scenarios.push_back(std::move(sc));
  }
}

void readParameters(JsonReader& r, const nlohmann::json& root, Project& p) {
  const auto* pj = r.object(root, "", "parameters", false);
  if (!pj) return;
  r.checkKeys(*pj, "/parameters", {"vehicle", "coolant", "lines", "losses", "heat_pump", "control", "solver"});
  auto& sp = p.parameters;
  if (const auto* o = r.object(*pj, "/parameters", "vehicle", false))
    readFields(r, *o, "/parameters/vehicle", kVehicleFields, sp.vehicle);
  if (const auto* o = r.object(*pj, "/parameters", "coolant", false))
    readFields(r, *o, "/parameters/coolant", kCoolantFields, sp.coolant);
  if (const auto* o = r.object(*pj, "/parameters", "lines", false)) {
    readFields(r, *o, "/parameters/lines", kLineFields, sp.lines, {"cells"});
    if (auto v = r.integer(*o, "/parameters/lines", "cells", false, 1, 100)) sp.lines.cells = static_cast<int>(*v);
  }
  if (const auto* o = r.object(*pj, "/parameters", "losses", false))
    readFields(r, *o, "/parameters/losses", kLossFields, sp.losses);
  if (const auto* o = r.object(*pj, "/parameters", "heat_pump", false))
    readFields(r, *o, "/parameters/heat_pump", kHeatPumpFields, sp.heatPump);
  if (const auto* o = r.object(*pj, "/parameters", "control", false))
    readFields(r, *o, "/parameters/control", kControlFields, sp.control);
  if (const auto* o = r.object(*pj, "/parameters", "solver", false))
    readFields(r, *o, "/parameters/solver", kSolverFields, sp);
}

void readStudy(JsonReader& r, const nlohmann::json& root, Project& p) {
  const auto* sj = r.object(root, "", "study", false);
  if (!sj) return;
  const std::string ptr = "/study";
  r.checkKeys(
      *sj, ptr,
      {"sequences", "seed", "policy", "exhaustive", "max_states", "time_limit_s", "threads", "multiway_valves"});
  auto& s = p.study;
  if (auto v = r.integer(*sj, ptr, "sequences", false, 1, 100000000)) s.sequences = static_cast<int>(*v);
  if (auto v = r.integer(*sj, ptr, "seed", false, 0, std::numeric_limits<std::int64_t>::max()))
    s.seed = static_cast<std::uint64_t>(*v);
  s.policy = readEnum(r, *sj, ptr, "policy", kPolicies, s.policy, false);
  if (auto v = r.boolean(*sj, ptr, "exhaustive", false)) s.exhaustive = *v;
  if (auto v = r.integer(*sj, ptr, "max_states", false, 1, std::numeric_limits<std::int64_t>::max())) s.maxStates = *v;
  if (auto v = r.number(*sj, ptr, "time_limit_s", false, 0, 1e7)) s.timeLimit_s = *v;
  if (auto v = r.integer(*sj, ptr, "threads", false, 0, 1024)) s.threads = static_cast<int>(*v);
  if (auto v = r.boolean(*sj, ptr, "multiway_valves", false)) s.multiwayValves = *v;
}

void readPumpPriority(JsonReader& r, const nlohmann::json& root, Project& p) {
  const auto* arr = r.array(root, "", "pump_priority", false);
  if (!arr) return;
  for (std::size_t i = 0; i < arr->size(); ++i) {
    const std::string ptr = "/pump_priority/" + std::to_string(i);
    if (!(*arr)[i].is_string()) {
      r.error(ptr, "expected a component id", "list pumped component ids, highest priority first");
      continue;
    }
    std::string id = (*arr)[i].get<std::string>();
    int idx = p.componentIndex(id);
    if (idx < 0)
      r.error(ptr, "unknown component \"" + id + "\"", "list only components of /components");
    else if (!p.components[idx].pump)
      r.error(ptr, "component \"" + id + "\" has no pump", "give it a pump or remove it from the priority list");
    p.pumpPriority.push_back(id);
  }
}

// ---- writing ------------------------------------------------------------------

ojson writeComponent(const Component& c) {
  ojson o = ojson::object();
  o["id"] = c.id;
  if (!c.name.empty()) o["name"] = c.name;
  o["kind"] = std::string(kindName(c.kind));
  if (c.pump) {
    ojson pj = ojson::object();
    pj["side"] = std::string(pumpSideName(c.pump->side));
    pj["head_kPa"] = c.pump->head_kPa;
    pj["max_flow_Lpm"] = c.pump->max_flow_Lpm;
    pj["efficiency"] = c.pump->efficiency;
    o["pump"] = pj;
  }
  // Parameters in the kind's order, explicit values only: a file states what
  // the user chose; defaults stay defaults.
  ojson params = ojson::object();
  for (const auto& spec : kindParameters(c.kind))
    if (auto it = c.params.find(std::string(spec.name)); it != c.params.end())
      params[std::string(spec.name)] = it->second;
  if (!params.empty()) o["params"] = params;
  return o;
}

ojson writeMode(const Project& p, const Mode& m) {
  ojson o = ojson::object();
  o["number"] = m.number;
  if (!m.name.empty()) o["name"] = m.name;
  const auto& k = m.conditions;
  ojson c = ojson::object();
  c["season"] = nameOf(kSeasons, int(k.season));
  c["vehicle"] = nameOf(kVehicleStates, int(k.vehicle));
  c["ambient_C"] = writeBand(k.ambient_C);
  c["cabin"] = nameOf(kCabinNeeds, int(k.cabin));
  c["cabin_action"] = nameOf(kActions, int(k.cabinAction));
  c["battery_C"] = writeBand(k.battery_C);
  c["battery_action"] = nameOf(kActions, int(k.batteryAction));
  c["drivetrain_C"] = writeBand(k.drivetrain_C);
  c["drivetrain_action"] = nameOf(kActions, int(k.drivetrainAction));
  o["conditions"] = c;
  ojson edges = ojson::array();
  for (const auto& e : m.edges) {
    ojson ej = ojson::object();
    ej["from"] = e.from >= 0 ? p.components[e.from].id : "";
    ej["to"] = e.to >= 0 ? p.components[e.to].id : "";
    edges.push_back(ej);
  }
  o["edges"] = edges;
  return o;
}

ojson writeScenario(const Scenario& s) {
  ojson o = ojson::object();
  o["name"] = s.name;
  o["kind"] = nameOf(kScenarioKinds, int(s.kind));
  if (s.kind == Scenario::Kind::Fixed) o["mode"] = s.mode;
  o["cycle"] = s.cycle;
  o["duration_s"] = s.duration_s;
  o["ambient_C"] = s.ambient_C;
  o["cabin0_C"] = s.cabin0_C;
  o["battery0_C"] = s.battery0_C;
  o["drivetrain0_C"] = s.drivetrain0_C;
  o["cabin_setpoint_C"] = s.cabinSetpoint_C;
  o["solar_W"] = s.solar_W;
  o["weight"] = s.weight;
  return o;
}

ojson writeParameters(const SimulationParameters& sp) {
  ojson o = ojson::object();
  o["vehicle"] = writeFields(kVehicleFields, sp.vehicle);
  o["coolant"] = writeFields(kCoolantFields, sp.coolant);
  ojson lines = writeFields(kLineFields, sp.lines);
  lines["cells"] = sp.lines.cells;
  o["lines"] = lines;
  o["losses"] = writeFields(kLossFields, sp.losses);
  o["heat_pump"] = writeFields(kHeatPumpFields, sp.heatPump);
  o["control"] = writeFields(kControlFields, sp.control);
  o["solver"] = writeFields(kSolverFields, sp);
  return o;
}

ojson writeStudy(const StudySettings& s) {
  ojson o = ojson::object();
  o["sequences"] = s.sequences;
  o["seed"] = s.seed;
  o["policy"] = std::string(policyName(s.policy));
  o["exhaustive"] = s.exhaustive;
  o["max_states"] = s.maxStates;
  o["time_limit_s"] = s.timeLimit_s;
  o["threads"] = s.threads;
  o["multiway_valves"] = s.multiwayValves;
  return o;
}

}  // namespace

Project projectFromJson(const nlohmann::json& root, const std::string& file) {
  JsonReader r(file);
  Project p;
  if (!root.is_object()) {
    r.error("", "a project file is a JSON object", "start the file with { \"format\": \"tmsarch-project\", ... }");
    throw InputError(r.diagnostics());
  }
  r.checkKeys(root, "",
              {"format", "schema_version", "name", "description", "components", "pump_priority", "modes", "scenarios",
               "parameters", "study"});
  auto format = r.string(root, "", "format", true);
  if (format && *format != kFormat)
    r.error("/format", "not a tmsarch project (format \"" + *format + "\")",
            std::string("a project file has \"format\": \"") + kFormat + "\"");
  if (auto v = r.integer(root, "", "schema_version", true, 0, 1000000); v && *v != Project::kSchemaVersion)
    r.error("/schema_version", "schema version " + std::to_string(*v) + " is not supported",
            "this version of tmsarch reads schema version " + std::to_string(Project::kSchemaVersion));
  p.name = r.string(root, "", "name", false).value_or("");
  p.description = r.string(root, "", "description", false).value_or("");
  readComponents(r, root, p);
  readPumpPriority(r, root, p);
  readModes(r, root, p);
  readScenarios(r, root, p);
  readParameters(r, root, p);
  readStudy(r, root, p);
  if (r.diagnostics().empty()) {
    for (auto& d : validateProject(p, file)) r.add(std::move(d));
  }
  if (!r.diagnostics().empty()) throw InputError(r.diagnostics());
  return p;
}

Project parseProject(std::string_view text, const std::string& file) {
  nlohmann::json root;
  try {
    root = nlohmann::json::parse(text.begin(), text.end());
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(JsonReader::parseErrorDiagnostic(text, file, e.byte, e.what()));
  }
  return projectFromJson(root, file);
}

Project loadProject(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError(Diagnostic{path, "", "cannot open the project file", "check the path and the file's permissions"});
  std::stringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw InputError(Diagnostic{path, "", "cannot read the project file", "check the file's permissions"});
  return parseProject(buffer.str(), path);
}

nlohmann::json projectToJson(const Project& p) {
  return nlohmann::json::parse(serializeProject(p));
}

std::string serializeProject(const Project& p) {
  ojson o = ojson::object();
  o["format"] = kFormat;
  o["schema_version"] = Project::kSchemaVersion;
  o["name"] = p.name;
  o["description"] = p.description;
  ojson comps = ojson::array();
  for (const auto& c : p.components) comps.push_back(writeComponent(c));
  o["components"] = comps;
  o["pump_priority"] = p.pumpPriority;
  ojson modes = ojson::array();
  for (const auto& m : p.modes) modes.push_back(writeMode(p, m));
  o["modes"] = modes;
  ojson scenarios = ojson::array();
  for (const auto& s : p.scenarios) scenarios.push_back(writeScenario(s));
  o["scenarios"] = scenarios;
  o["parameters"] = writeParameters(p.parameters);
  o["study"] = writeStudy(p.study);
  return o.dump(2) + "\n";
}

void saveProject(const Project& project, const std::string& path) {
  namespace fs = std::filesystem;
  const std::string text = serializeProject(project);
  const fs::path target(path);
  fs::path tmp = target;
  tmp += ".tmp-save";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out)
      throw InputError(
          Diagnostic{path, "", "cannot write the project file", "check the folder exists and is writable"});
    out << text;
    out.flush();
    if (!out) {
      out.close();
      std::error_code ec;
      fs::remove(tmp, ec);
      throw InputError(
          Diagnostic{path, "", "writing the project file failed (disk full?)", "free space and save again"});
    }
  }
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw InputError(
        Diagnostic{path, "", "cannot replace the project file: " + ec.message(), "check the file is not read-only"});
  }
}

std::vector<Diagnostic> validateProject(const Project& p, const std::string& file) {
  std::vector<Diagnostic> out;
  for (std::size_t m = 0; m < p.modes.size(); ++m) {
    const auto& mode = p.modes[m];
    bool edgesValid = !mode.edges.empty();
    for (const auto& e : mode.edges)
      edgesValid = edgesValid && e.from >= 0 && e.to >= 0 && e.from != e.to && e.from < int(p.components.size()) &&
                   e.to < int(p.components.size());
    if (edgesValid) analyzeMode(p, static_cast<int>(m), &out, file);
  }
  // Two modes that a supervisor cannot tell apart and that ask for different
  // heat transfers contradict each other.
  for (std::size_t a = 0; a < p.modes.size(); ++a)
    for (std::size_t b = a + 1; b < p.modes.size(); ++b)
      if (p.modes[a].conditions == p.modes[b].conditions && p.modes[a].edges != p.modes[b].edges)
        out.push_back({file, "/modes/" + std::to_string(b) + "/conditions",
                       "modes " + std::to_string(p.modes[a].number) + " and " + std::to_string(p.modes[b].number) +
                           " have identical conditions but different heat transfers",
                       "change the conditions of one of them so that mode selection can tell them apart"});
  for (std::size_t s = 0; s < p.scenarios.size(); ++s) {
    const auto& sc = p.scenarios[s];
    if (sc.kind == Scenario::Kind::Fixed && p.modeIndex(sc.mode) < 0)
      out.push_back({file, "/scenarios/" + std::to_string(s) + "/mode",
                     "scenario \"" + sc.name + "\" holds mode " + std::to_string(sc.mode) + ", which is not defined",
                     "use the number of a mode in /modes"});
  }
  return out;
}

std::string_view defaultProjectText() {
  return embedded::defaultProjectJson();
}

const Project& defaultProject() {
  static const Project project = parseProject(defaultProjectText(), "<default project>");
  return project;
}

}  // namespace tmsarch
