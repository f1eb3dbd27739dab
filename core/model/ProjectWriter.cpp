// Project -> canonical JSON text (keys in schema order, 2-space indentation).

#include <cmath>

#include <nlohmann/json.hpp>

#include "core/model/ComponentKinds.h"
#include "core/model/ObjectiveFile.h"
#include "core/model/ProjectFile.h"
#include "core/model/ProjectSchema.h"

namespace tmsarch {
namespace {

using namespace schema;
using ojson = nlohmann::ordered_json;

template <typename S, std::size_t N>
ojson writeFields(const Field<S> (&fields)[N], const S& in) {
  ojson o = ojson::object();
  for (const auto& f : fields) o[f.key] = in.*f.member;
  return o;
}

ojson writeBand(const Band& band) {
  ojson o = ojson::object();
  if (band.lo != -INFINITY) o["min"] = band.lo;
  if (band.hi != INFINITY) o["max"] = band.hi;
  return o;
}

ojson writeComponent(const Component& c) {
  ojson o = ojson::object();
  o["id"] = c.id;
  if (!c.name.empty()) o["name"] = c.name;
  o["kind"] = std::string(kindName(c.kind));
  if (c.pump) {
    ojson pj = ojson::object();
    pj["side"] = std::string(pumpSideName(c.pump->side));
    for (const auto& f : kPumpFields) pj[f.key] = (*c.pump).*f.member;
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
  const int n = static_cast<int>(p.components.size());
  ojson edges = ojson::array();
  for (const auto& e : m.edges) {
    ojson ej = ojson::object();
    ej["from"] = e.from >= 0 && e.from < n ? p.components[e.from].id : "";
    ej["to"] = e.to >= 0 && e.to < n ? p.components[e.to].id : "";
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
  for (const auto& f : kScenarioFields) o[f.key] = s.*f.member;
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
  o["charging"] = writeFields(kChargingFields, sp.charging);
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
  // Written only when set, so that a project without screening reads and
  // writes as it did before the field existed.
  if (s.screen != 0) o["screen"] = s.screen;
  return o;
}

ojson writeUncertainty(const UncertaintySettings& u) {
  ojson o = ojson::object();
  o["samples"] = u.samples;
  o["seed"] = u.seed;
  o["spreads"] = writeFields(kSpreadFields, u.spreads);
  return o;
}

ojson writeTuning(const TuningSettings& t) {
  ojson o = ojson::object();
  o["enabled"] = t.enabled;
  o["budget"] = t.budget;
  o["ranks_beyond_front"] = t.ranksBeyondFront;
  ojson quantities = ojson::array();
  for (const TunableQuantity& q : t.quantities) {
    ojson j = ojson::object();
    j["quantity"] = std::string(tunableKindName(q.kind));
    if (q.kind == TunableKind::PumpHead) {
      j["mode"] = q.mode;
      j["pump"] = q.pump;
    }
    j["lower"] = q.lower;
    j["upper"] = q.upper;
    if (q.nominal) j["nominal"] = *q.nominal;
    quantities.push_back(j);
  }
  o["quantities"] = quantities;
  return o;
}

}  // namespace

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
  // Written only when it differs from the defaults, so that a project
  // without a robust front reads and writes as it did before the section.
  if (p.uncertainty != UncertaintySettings{}) o["uncertainty"] = writeUncertainty(p.uncertainty);
  // Written only when it differs from the defaults, so that a project that
  // tunes nothing reads and writes as it did before the section.
  if (p.tuning != TuningSettings{}) o["tuning"] = writeTuning(p.tuning);
  // Written only when there are any, so that a project never brushed reads
  // and writes as it did before brushes were saved.
  if (!p.brushes.empty()) {
    ojson brushes = ojson::array();
    for (const MetricBrush& b : p.brushes) brushes.push_back({{"metric", b.metric}, {"min", b.min}, {"max", b.max}});
    o["brushes"] = brushes;
  }
  // Written only when stated, so that a project without one reads and
  // writes as it did before objectives were saved (and says so on opening).
  if (p.objective) o["objective"] = objectiveToJson(*p.objective);
  // Text typed into the GUI is valid UTF-8; anything else is replaced rather
  // than making the save throw.
  return o.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

nlohmann::json projectToJson(const Project& p) {
  return nlohmann::json::parse(serializeProject(p));
}

}  // namespace tmsarch
