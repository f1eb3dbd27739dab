// JSON -> Project. Reading checks the shape of the file (types, keys, names
// of enumerations, references to components); the meaning of the values is
// checked afterwards by ProjectValidator, which also serves in-memory edits.

#include <algorithm>
#include <climits>
#include <cmath>
#include <limits>
#include <optional>

#include <nlohmann/json.hpp>

#include "core/model/ComponentKinds.h"
#include "core/model/JsonReader.h"
#include "core/model/ObjectiveFile.h"
#include "core/model/ProjectFile.h"
#include "core/model/ProjectMigration.h"
#include "core/model/ProjectSchema.h"
#include "core/model/ProjectValidator.h"

namespace tmsarch {
namespace {

using namespace schema;
constexpr double kInf = std::numeric_limits<double>::infinity();

template <typename E, std::size_t N>
E readEnum(JsonReader& r, const nlohmann::json& obj, const std::string& ptr, const char* key,
           const EnumName (&table)[N], E fallback, bool required = true) {
  auto s = r.string(obj, ptr, key, required);
  if (!s) return fallback;
  for (const auto& e : table)
    if (*s == e.name) return static_cast<E>(e.value);
  std::vector<std::string> names;
  std::string allowed;
  for (const auto& e : table) {
    names.emplace_back(e.name);
    allowed += std::string(allowed.empty() ? "" : ", ") + e.name;
  }
  std::string guess = JsonReader::closestMatch(*s, names);
  r.error(ptr + "/" + key, "unknown value \"" + JsonReader::printable(*s) + "\"",
          (guess.empty() ? "" : "did you mean \"" + guess + "\"? ") + "use one of: " + allowed);
  return fallback;
}

// Numbers are taken as written when they are finite; their physical range is
// the validator's business.
std::optional<double> readNumber(JsonReader& r, const nlohmann::json& obj, const std::string& ptr, const char* key,
                                 bool required) {
  return r.number(obj, ptr, key, required, -kInf, kInf);
}

std::optional<int> readInt(JsonReader& r, const nlohmann::json& obj, const std::string& ptr, const char* key,
                           bool required) {
  auto v = r.integer(obj, ptr, key, required, INT_MIN, INT_MAX);
  if (!v) return std::nullopt;
  return static_cast<int>(*v);
}

template <typename S, std::size_t N>
void readFields(JsonReader& r, const nlohmann::json& obj, const std::string& ptr, const Field<S> (&fields)[N], S& out,
                std::initializer_list<const char*> extraKeys = {}) {
  std::vector<std::string> known;
  for (const auto& f : fields) known.push_back(f.key);
  for (const char* k : extraKeys) known.push_back(k);
  r.checkKeys(obj, ptr, known);
  for (const auto& f : fields)
    if (auto v = readNumber(r, obj, ptr, f.key, f.required)) out.*f.member = *v;
}

Band readBand(JsonReader& r, const nlohmann::json& obj, const std::string& ptr, const char* key) {
  Band band;
  auto it = obj.find(key);
  if (it == obj.end()) return band;
  const std::string p = ptr + "/" + key;
  if (!it->is_object()) {
    r.error(p, "expected an object {\"min\": ..., \"max\": ...}, not " + std::string(it->type_name()),
            "give the band's bounds in degC; omit a side to leave it open");
    return band;
  }
  r.checkKeys(*it, p, {"min", "max"});
  if (auto v = readNumber(r, *it, p, "min", false)) band.lo = *v;
  if (auto v = readNumber(r, *it, p, "max", false)) band.hi = *v;
  return band;
}

std::string kindList() {
  std::string kinds;
  for (auto k : allKinds()) kinds += std::string(kinds.empty() ? "" : ", ") + std::string(kindName(k));
  return kinds;
}

Component readComponent(JsonReader& r, const nlohmann::json& c, const std::string& ptr) {
  Component comp;
  r.checkKeys(c, ptr, {"id", "name", "kind", "pump", "params"});
  comp.id = r.string(c, ptr, "id", true).value_or("");
  comp.name = r.string(c, ptr, "name", false).value_or("");
  bool kindKnown = false;
  if (auto kind = r.string(c, ptr, "kind", true)) {
    if (auto k = kindFromName(*kind)) {
      comp.kind = *k;
      kindKnown = true;
    } else {
      r.error(ptr + "/kind", "unknown component kind \"" + JsonReader::printable(*kind) + "\"",
              "use one of: " + kindList());
    }
  }
  if (auto it = c.find("pump"); it != c.end()) {
    const std::string pp = ptr + "/pump";
    if (!it->is_object()) {
      r.error(pp, "expected a pump object, not " + std::string(it->type_name()),
              "write {\"side\": \"inlet\"} or {\"side\": \"outlet\"}");
    } else {
      PumpSpec pump;
      readFields(r, *it, pp, kPumpFields, pump, {"side"});
      if (auto side = r.string(*it, pp, "side", true)) {
        if (auto s = pumpSideFromName(*side))
          pump.side = *s;
        else
          r.error(pp + "/side", "unknown pump side \"" + JsonReader::printable(*side) + "\"",
                  "use \"inlet\" or \"outlet\"");
      }
      comp.pump = pump;
    }
  }
  if (auto it = c.find("params"); it != c.end()) {
    const std::string pp = ptr + "/params";
    if (!it->is_object()) {
      r.error(pp, "expected an object of named parameters, not " + std::string(it->type_name()),
              "write {\"name_unit\": value, ...}");
    } else if (kindKnown) {  // without a kind, the parameter names cannot be judged
      std::vector<std::string> names;
      for (const auto& s : kindParameters(comp.kind)) names.emplace_back(s.name);
      for (const auto& [key, value] : it->items()) {
        if (!findKindParameter(comp.kind, key)) {
          std::string guess = JsonReader::closestMatch(key, names);
          std::string all;
          for (const auto& n : names) all += (all.empty() ? "" : ", ") + n;
          r.error(pp + "/" + JsonReader::escapePointer(key),
                  "a " + std::string(kindName(comp.kind)) + " has no parameter \"" + JsonReader::printable(key) + "\"",
                  (guess.empty() ? "" : "did you mean \"" + guess + "\"? ") + "use one of: " + all);
          continue;
        }
        if (auto v = readNumber(r, *it, pp, key.c_str(), true)) comp.params[key] = *v;
      }
    }
  }
  return comp;
}

void readComponents(JsonReader& r, const nlohmann::json& root, Project& p) {
  const auto* arr = r.array(root, "", "components", true);
  if (!arr) return;
  for (std::size_t i = 0; i < arr->size(); ++i) {
    const std::string ptr = "/components/" + std::to_string(i);
    const auto& c = (*arr)[i];
    if (!c.is_object()) {
      r.error(ptr, "expected a component object, not " + std::string(c.type_name()),
              "write {\"id\": ..., \"kind\": ...}");
      p.components.emplace_back();  // keeps later indices equal to the file's
      continue;
    }
    p.components.push_back(readComponent(r, c, ptr));
  }
}

int readComponentRef(JsonReader& r, const Project& p, const nlohmann::json& obj, const std::string& ptr,
                     const char* key) {
  auto id = r.string(obj, ptr, key, true);
  if (!id) return -1;
  int idx = id->empty() ? -1 : p.componentIndex(*id);
  if (idx < 0) {
    std::vector<std::string> ids;
    std::string list;
    for (const auto& c : p.components)
      if (!c.id.empty()) {
        ids.push_back(c.id);
        list += (list.empty() ? "" : ", ") + c.id;
      }
    std::string guess = JsonReader::closestMatch(*id, ids);
    r.error(ptr + "/" + key, "unknown component \"" + JsonReader::printable(*id) + "\"",
            (guess.empty() ? "" : "did you mean \"" + guess + "\"? ") + "use a component of the library (" + list +
                ") or add it to /components");
  }
  return idx;
}

ModeConditions readConditions(JsonReader& r, const nlohmann::json& cj, const std::string& cp) {
  r.checkKeys(cj, cp,
              {"season", "vehicle", "ambient_C", "cabin", "cabin_action", "battery_C", "battery_action", "drivetrain_C",
               "drivetrain_action"});
  ModeConditions k;
  k.season = readEnum(r, cj, cp, "season", kSeasons, Season::Winter);
  k.vehicle = readEnum(r, cj, cp, "vehicle", kVehicleStates,
                       k.season == Season::Charging ? VehicleState::Charging : VehicleState::Driving, false);
  k.ambient_C = readBand(r, cj, cp, "ambient_C");
  k.cabin = readEnum(r, cj, cp, "cabin", kCabinNeeds, CabinNeed::Off);
  k.cabinAction = readEnum(r, cj, cp, "cabin_action", kActions, ThermalAction::Neutral, false);
  k.battery_C = readBand(r, cj, cp, "battery_C");
  k.batteryAction = readEnum(r, cj, cp, "battery_action", kActions, ThermalAction::Neutral, false);
  k.drivetrain_C = readBand(r, cj, cp, "drivetrain_C");
  k.drivetrainAction = readEnum(r, cj, cp, "drivetrain_action", kActions, ThermalAction::Neutral, false);
  return k;
}

Mode readMode(JsonReader& r, const Project& p, const nlohmann::json& m, const std::string& ptr) {
  Mode mode;
  r.checkKeys(m, ptr, {"number", "name", "conditions", "edges"});
  if (auto v = readInt(r, m, ptr, "number", true)) mode.number = *v;
  mode.name = r.string(m, ptr, "name", false).value_or("");
  if (const auto* cj = r.object(m, ptr, "conditions", true))
    mode.conditions = readConditions(r, *cj, ptr + "/conditions");
  if (const auto* ej = r.array(m, ptr, "edges", true)) {
    for (std::size_t e = 0; e < ej->size(); ++e) {
      const std::string ep = ptr + "/edges/" + std::to_string(e);
      const auto& ed = (*ej)[e];
      if (!ed.is_object()) {
        r.error(ep, "expected a heat transfer {\"from\": A, \"to\": B}, not " + std::string(ed.type_name()),
                "write the edge as an object");
        mode.edges.push_back({-1, -1});  // keeps edge numbering for later pointers
        continue;
      }
      r.checkKeys(ed, ep, {"from", "to"});
      int from = readComponentRef(r, p, ed, ep, "from");
      int to = readComponentRef(r, p, ed, ep, "to");
      mode.edges.push_back({from, to});
    }
  }
  return mode;
}

void readModes(JsonReader& r, const nlohmann::json& root, Project& p) {
  const auto* arr = r.array(root, "", "modes", true);
  if (!arr) return;
  for (std::size_t i = 0; i < arr->size(); ++i) {
    const std::string ptr = "/modes/" + std::to_string(i);
    const auto& m = (*arr)[i];
    if (!m.is_object()) {
      r.error(ptr, "expected a mode object, not " + std::string(m.type_name()),
              "write {\"number\": ..., \"conditions\": {...}, \"edges\": [...]}");
      p.modes.emplace_back();
      continue;
    }
    p.modes.push_back(readMode(r, p, m, ptr));
  }
}

Scenario readScenario(JsonReader& r, const nlohmann::json& s, const std::string& ptr) {
  std::vector<std::string> known{"name", "kind", "mode", "cycle"};
  for (const auto& f : kScenarioFields) known.push_back(f.key);
  r.checkKeys(s, ptr, known);
  Scenario sc;
  sc.name = r.string(s, ptr, "name", true).value_or("");
  sc.kind = readEnum(r, s, ptr, "kind", kScenarioKinds, Scenario::Kind::Fixed);
  if (sc.kind == Scenario::Kind::Fixed) {
    if (auto v = readInt(r, s, ptr, "mode", true)) sc.mode = *v;
  } else if (s.contains("mode")) {
    r.error(ptr + "/mode", "a dynamic scenario picks its modes itself", "remove \"mode\" or make the scenario fixed");
  }
  sc.cycle = r.string(s, ptr, "cycle", false).value_or("default");
  for (const auto& f : kScenarioFields)
    if (auto v = readNumber(r, s, ptr, f.key, f.required)) sc.*f.member = *v;
  return sc;
}

void readScenarios(JsonReader& r, const nlohmann::json& root, Project& p) {
  const auto* arr = r.array(root, "", "scenarios", true);
  if (!arr) return;
  for (std::size_t i = 0; i < arr->size(); ++i) {
    const std::string ptr = "/scenarios/" + std::to_string(i);
    const auto& s = (*arr)[i];
    if (!s.is_object()) {
      r.error(ptr, "expected a scenario object, not " + std::string(s.type_name()),
              "write {\"name\": ..., \"kind\": ...}");
      p.scenarios.emplace_back();
      continue;
    }
    p.scenarios.push_back(readScenario(r, s, ptr));
  }
}

void readParameters(JsonReader& r, const nlohmann::json& root, Project& p) {
  const auto* pj = r.object(root, "", "parameters", false);
  if (!pj) return;
  const std::string ptr = "/parameters";
  r.checkKeys(*pj, ptr, {"vehicle", "coolant", "lines", "losses", "heat_pump", "control", "charging", "solver"});
  auto& sp = p.parameters;
  if (const auto* o = r.object(*pj, ptr, "vehicle", false))
    readFields(r, *o, ptr + "/vehicle", kVehicleFields, sp.vehicle);
  if (const auto* o = r.object(*pj, ptr, "coolant", false))
    readFields(r, *o, ptr + "/coolant", kCoolantFields, sp.coolant);
  if (const auto* o = r.object(*pj, ptr, "lines", false)) {
    readFields(r, *o, ptr + "/lines", kLineFields, sp.lines, {"cells"});
    if (auto v = readInt(r, *o, ptr + "/lines", "cells", false)) sp.lines.cells = *v;
  }
  if (const auto* o = r.object(*pj, ptr, "losses", false)) readFields(r, *o, ptr + "/losses", kLossFields, sp.losses);
  if (const auto* o = r.object(*pj, ptr, "heat_pump", false))
    readFields(r, *o, ptr + "/heat_pump", kHeatPumpFields, sp.heatPump);
  if (const auto* o = r.object(*pj, ptr, "control", false))
    readFields(r, *o, ptr + "/control", kControlFields, sp.control);
  if (const auto* o = r.object(*pj, ptr, "charging", false))
    readFields(r, *o, ptr + "/charging", kChargingFields, sp.charging);
  if (const auto* o = r.object(*pj, ptr, "solver", false)) readFields(r, *o, ptr + "/solver", kSolverFields, sp);
}

void readStudy(JsonReader& r, const nlohmann::json& root, Project& p) {
  const auto* sj = r.object(root, "", "study", false);
  if (!sj) return;
  const std::string ptr = "/study";
  auto& s = p.study;
  readFields(r, *sj, ptr, kStudyFields, s,
             {"sequences", "seed", "policy", "exhaustive", "max_states", "threads", "multiway_valves", "screen"});
  if (auto v = readInt(r, *sj, ptr, "sequences", false)) s.sequences = *v;
  if (auto v = r.unsignedInteger(*sj, ptr, "seed", false)) s.seed = *v;
  s.policy = readEnum(r, *sj, ptr, "policy", kPolicies, s.policy, false);
  if (auto v = r.boolean(*sj, ptr, "exhaustive", false)) s.exhaustive = *v;
  if (auto v = r.integer(*sj, ptr, "max_states", false, INT64_MIN, INT64_MAX)) s.maxStates = *v;
  if (auto v = readInt(r, *sj, ptr, "threads", false)) s.threads = *v;
  if (auto v = r.boolean(*sj, ptr, "multiway_valves", false)) s.multiwayValves = *v;
  if (auto v = readInt(r, *sj, ptr, "screen", false)) s.screen = *v;
}

void readUncertainty(JsonReader& r, const nlohmann::json& root, Project& p) {
  const auto* uj = r.object(root, "", "uncertainty", false);
  if (!uj) return;
  const std::string ptr = "/uncertainty";
  auto& u = p.uncertainty;
  r.checkKeys(*uj, ptr, {"samples", "seed", "spreads"});
  if (auto v = readInt(r, *uj, ptr, "samples", false)) u.samples = *v;
  if (auto v = r.unsignedInteger(*uj, ptr, "seed", false)) u.seed = *v;
  if (const auto* o = r.object(*uj, ptr, "spreads", false))
    readFields(r, *o, ptr + "/spreads", kSpreadFields, u.spreads);
}

void readTunable(JsonReader& r, const nlohmann::json& v, const std::string& ptr, TunableQuantity& q) {
  r.checkKeys(v, ptr, std::vector<std::string>(std::begin(kTunableKeys), std::end(kTunableKeys)));
  q.kind = readEnum(r, v, ptr, "quantity", kTunableKinds, TunableKind::PumpHead);
  if (q.kind == TunableKind::PumpHead) {
    if (auto m = readInt(r, v, ptr, "mode", true)) q.mode = *m;
    q.pump = r.string(v, ptr, "pump", true).value_or("");
  } else if (v.contains("mode") || v.contains("pump")) {
    r.error(ptr + "/" + (v.contains("mode") ? "mode" : "pump"),
            std::string("a ") + std::string(tunableKindName(q.kind)) + " setpoint holds in every mode",
            "remove \"mode\" and \"pump\"; they belong to a \"pump_head\" quantity");
  }
  if (auto lo = readNumber(r, v, ptr, "lower", true)) q.lower = *lo;
  if (auto hi = readNumber(r, v, ptr, "upper", true)) q.upper = *hi;
  q.nominal = readNumber(r, v, ptr, "nominal", false);
}

void readTuning(JsonReader& r, const nlohmann::json& root, Project& p) {
  const auto* tj = r.object(root, "", "tuning", false);
  if (!tj) return;
  const std::string ptr = "/tuning";
  auto& t = p.tuning;
  r.checkKeys(*tj, ptr, std::vector<std::string>(std::begin(kTuningKeys), std::end(kTuningKeys)));
  if (auto v = r.boolean(*tj, ptr, "enabled", false)) t.enabled = *v;
  if (auto v = readInt(r, *tj, ptr, "budget", false)) t.budget = *v;
  if (auto v = readInt(r, *tj, ptr, "ranks_beyond_front", false)) t.ranksBeyondFront = *v;
  const auto* arr = r.array(*tj, ptr, "quantities", false);
  if (!arr) return;
  for (std::size_t i = 0; i < arr->size(); ++i) {
    const auto& v = (*arr)[i];
    const std::string qp = ptr + "/quantities/" + std::to_string(i);
    TunableQuantity q;
    if (!v.is_object()) {
      r.error(
          qp,
          "expected an object {\"quantity\": ..., \"lower\": ..., \"upper\": ...}, not " + std::string(v.type_name()),
          "give each tunable quantity as an object, e.g. {\"quantity\": \"pump_head\", \"mode\": 1, \"pump\": "
          "\"LCC\", \"lower\": 0.25, \"upper\": 1}");
    } else {
      readTunable(r, v, qp, q);
    }
    t.quantities.push_back(std::move(q));
  }
}

void readBrushes(JsonReader& r, const nlohmann::json& root, Project& p) {
  const auto* arr = r.array(root, "", "brushes", false);
  if (!arr) return;
  for (std::size_t i = 0; i < arr->size(); ++i) {
    const auto& v = (*arr)[i];
    const std::string ptr = "/brushes/" + std::to_string(i);
    if (!v.is_object()) {
      r.error(ptr,
              "expected an object {\"metric\": ..., \"min\": ..., \"max\": ...}, not " + std::string(v.type_name()),
              "give each brushed range as the metric's key and its bounds");
      continue;
    }
    r.checkKeys(v, ptr, {"metric", "min", "max"});
    MetricBrush b;
    b.metric = r.string(v, ptr, "metric", true).value_or("");
    if (auto lo = readNumber(r, v, ptr, "min", true)) b.min = *lo;
    if (auto hi = readNumber(r, v, ptr, "max", true)) b.max = *hi;
    p.brushes.push_back(std::move(b));
  }
}

void readObjectiveSection(JsonReader& r, const nlohmann::json& root, Project& p) {
  const auto* o = r.object(root, "", "objective", false);
  if (o) p.objective = readObjective(r, *o, "/objective");
}

void readPumpPriority(JsonReader& r, const nlohmann::json& root, Project& p) {
  const auto* arr = r.array(root, "", "pump_priority", false);
  if (!arr) return;
  for (std::size_t i = 0; i < arr->size(); ++i) {
    const auto& v = (*arr)[i];
    if (!v.is_string()) {
      r.error("/pump_priority/" + std::to_string(i), "expected a component id, not " + std::string(v.type_name()),
              "list pumped component ids as strings, highest priority first");
      p.pumpPriority.emplace_back();
      continue;
    }
    p.pumpPriority.push_back(v.get<std::string>());
  }
}

// Reads the structure of the file into `p`; problems of structure go to `r`.
// Throws only when the document is not a tmsarch project at all.
void readProject(JsonReader& r, const nlohmann::json& root, Project& p) {
  if (!root.is_object()) {
    r.error("", std::string("a project file is a JSON object, not ") + root.type_name(),
            "start the file with { \"format\": \"tmsarch-project\", ... }");
    throw InputError(r.diagnostics());
  }
  r.checkKeys(root, "",
              {"format", "schema_version", "name", "description", "components", "pump_priority", "modes", "scenarios",
               "parameters", "study", "uncertainty", "tuning", "brushes", "objective"});
  auto format = r.string(root, "", "format", true);
  if (format && *format != kFormat) {
    r.error("/format", "not a tmsarch project (format \"" + JsonReader::printable(*format) + "\")",
            std::string("a project file has \"format\": \"") + kFormat +
                "\"; architecture files are read by tmsarch-cli verify");
    throw InputError(r.diagnostics());  // another kind of file: its contents would only produce noise
  }
  if (auto v = r.integer(root, "", "schema_version", true, INT64_MIN, INT64_MAX); v && *v != Project::kSchemaVersion) {
    r.error("/schema_version", "schema version " + std::to_string(*v) + " is not supported",
            "this version of tmsarch reads schema version " + std::to_string(Project::kSchemaVersion) +
                (*v > Project::kSchemaVersion ? "; the file was written by a newer tmsarch" : ""));
    throw InputError(r.diagnostics());
  }
  p.name = r.string(root, "", "name", false).value_or("");
  p.description = r.string(root, "", "description", false).value_or("");
  readComponents(r, root, p);
  readPumpPriority(r, root, p);
  readModes(r, root, p);
  readScenarios(r, root, p);
  readParameters(r, root, p);
  readStudy(r, root, p);
  readUncertainty(r, root, p);
  readTuning(r, root, p);
  readBrushes(r, root, p);
  readObjectiveSection(r, root, p);
}

// Every index a loaded project holds points at something that exists. The
// reader only leaves placeholders ({-1, -1} edges, empty components) beside a
// diagnostic, so this holds whenever reading found no problem; checked anyway
// because an editor indexing with -1 would crash rather than report.
void checkIndices(JsonReader& r, const Project& p) {
  const int n = static_cast<int>(p.components.size());
  for (std::size_t m = 0; m < p.modes.size(); ++m)
    for (std::size_t e = 0; e < p.modes[m].edges.size(); ++e) {
      const HeatTransfer& h = p.modes[m].edges[e];
      if (h.from < 0 || h.from >= n || h.to < 0 || h.to >= n)
        r.error("/modes/" + std::to_string(m) + "/edges/" + std::to_string(e),
                "the heat transfer does not join two components of the library",
                "give \"from\" and \"to\" as ids of /components");
    }
}

// A missing or duplicated component makes every reference to it unknown:
// tens of "unknown component" lines would bury the one line that says why.
// The root cause goes first; of its consequences the first is kept, with a
// count of the rest (docs/method.md#faults).
std::vector<Diagnostic> rootCausesFirst(std::vector<Diagnostic> all) {
  auto startsWith = [](const std::string& text, const char* prefix) { return text.rfind(prefix, 0) == 0; };
  auto isRoot = [&](const Diagnostic& d) {
    return startsWith(d.message, "duplicate component id") || startsWith(d.message, "the project has no components");
  };
  auto isConsequence = [&](const Diagnostic& d) {
    return startsWith(d.message, "unknown component \"") ||
           d.message.find("does not join two components") != std::string::npos;
  };
  if (std::none_of(all.begin(), all.end(), isRoot)) return all;
  std::vector<Diagnostic> roots, rest;
  std::optional<Diagnostic> firstConsequence;
  int more = 0;
  for (Diagnostic& d : all) {
    if (isRoot(d)) {
      roots.push_back(std::move(d));
    } else if (isConsequence(d)) {
      if (!firstConsequence)
        firstConsequence = std::move(d);
      else
        ++more;
    } else {
      rest.push_back(std::move(d));
    }
  }
  if (firstConsequence) {
    if (more > 0)
      firstConsequence->message += " (and " + std::to_string(more) +
                                   " more references to unknown components, which follow from the problem above)";
    roots.push_back(std::move(*firstConsequence));
  }
  for (Diagnostic& d : rest) roots.push_back(std::move(d));
  return roots;
}

}  // namespace

Project projectFromJson(nlohmann::json root, const std::string& file, ProjectMigration* migration) {
  ProjectMigration m = migrateProjectDocument(root, file);
  if (migration) *migration = std::move(m);
  JsonReader r(file);
  Project p;
  readProject(r, root, p);
  std::vector<Diagnostic> all = r.diagnostics();
  for (auto& d : ProjectValidator(p, file, &r.diagnostics()).run()) all.push_back(std::move(d));
  if (!all.empty()) throw InputError(rootCausesFirst(std::move(all)));
  return p;
}

LoadedProject projectFromJsonForEditing(nlohmann::json root, const std::string& file) {
  LoadedProject loaded;
  loaded.migration = migrateProjectDocument(root, file);
  JsonReader r(file);
  readProject(r, root, loaded.project);
  if (r.diagnostics().empty()) checkIndices(r, loaded.project);
  if (!r.diagnostics().empty()) {
    // The structure is broken: report it together with what the validator
    // can still say, as the strict load does, and open nothing.
    std::vector<Diagnostic> all = r.diagnostics();
    for (auto& d : ProjectValidator(loaded.project, file, &r.diagnostics()).run()) all.push_back(std::move(d));
    throw InputError(rootCausesFirst(std::move(all)));
  }
  loaded.problems = ProjectValidator(loaded.project, file).run();
  return loaded;
}

}  // namespace tmsarch
