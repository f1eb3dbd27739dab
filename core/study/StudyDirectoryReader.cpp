#include "core/study/StudyDirectoryReader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <exception>
#include <filesystem>
#include <limits>
#include <mutex>
#include <set>

#include <nlohmann/json.hpp>

#include "core/model/ArchitectureFile.h"
#include "core/model/AtomicFile.h"
#include "core/model/Diagnostic.h"
#include "core/model/JsonReader.h"
#include "core/model/ObjectiveFile.h"
#include "core/model/ProjectFile.h"
#include "core/model/ProjectSchema.h"
#include "core/study/FrontExplanation.h"
#include "core/study/ParallelFor.h"
#include "core/study/ResultsFiles.h"
#include "core/study/ScenarioResultKeys.h"

namespace tmsarch {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const char* const kRerun = "run the study again into this directory (tmsarch-cli study --out DIR)";

[[noreturn]] void refuse(const std::string& file, const std::string& where, const std::string& message,
                         const std::string& fix = kRerun) {
  throw InputError(Diagnostic{file, where, message, fix});
}

// Typed access to results.json and run.json that names the pointer of a
// value of the wrong type. Unknown keys are never looked at.
class Fields {
 public:
  explicit Fields(std::string file) : file_(std::move(file)) {}

  const json& member(const json& obj, const std::string& ptr, const char* key) const {
    if (!obj.is_object()) refuse(file_, ptr, "expected an object");
    auto it = obj.find(key);
    if (it == obj.end()) refuse(file_, ptr + "/" + key, std::string("the key \"") + key + "\" is missing");
    return *it;
  }
  const json* optionalMember(const json& obj, const char* key) const {
    auto it = obj.find(key);
    return it == obj.end() ? nullptr : &*it;
  }
  // null stands for a value that was not finite when written.
  double number(const json& obj, const std::string& ptr, const char* key) const {
    const json& v = member(obj, ptr, key);
    if (v.is_null()) return std::numeric_limits<double>::quiet_NaN();
    if (!v.is_number()) refuse(file_, ptr + "/" + key, "expected a number");
    return v.get<double>();
  }
  // 0 for a metric written as null (a failed run): what the pipeline holds then.
  double metric(const json& obj, const std::string& ptr, const char* key) const {
    const json& v = member(obj, ptr, key);
    return v.is_null() ? 0.0 : number(obj, ptr, key);
  }
  std::optional<double> optionalNumber(const json& obj, const std::string& ptr, const char* key) const {
    const json& v = member(obj, ptr, key);
    if (v.is_null()) return std::nullopt;
    return number(obj, ptr, key);
  }
  std::int64_t integer(const json& obj, const std::string& ptr, const char* key) const {
    const json& v = member(obj, ptr, key);
    if (!v.is_number_integer()) refuse(file_, ptr + "/" + key, "expected a whole number");
    return v.get<std::int64_t>();
  }
  bool boolean(const json& obj, const std::string& ptr, const char* key) const {
    const json& v = member(obj, ptr, key);
    if (!v.is_boolean()) refuse(file_, ptr + "/" + key, "expected true or false");
    return v.get<bool>();
  }
  std::string string(const json& obj, const std::string& ptr, const char* key) const {
    const json& v = member(obj, ptr, key);
    if (!v.is_string()) refuse(file_, ptr + "/" + key, "expected a string");
    return v.get<std::string>();
  }
  std::optional<std::string> optionalString(const json& obj, const std::string& ptr, const char* key) const {
    const json& v = member(obj, ptr, key);
    if (v.is_null()) return std::nullopt;
    return string(obj, ptr, key);
  }
  const json& array(const json& obj, const std::string& ptr, const char* key) const {
    const json& v = member(obj, ptr, key);
    if (!v.is_array()) refuse(file_, ptr + "/" + key, "expected an array");
    return v;
  }
  std::vector<int> integers(const json& obj, const std::string& ptr, const char* key) const {
    std::vector<int> out;
    const json& a = array(obj, ptr, key);
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (!a[i].is_number_integer())
        refuse(file_, ptr + "/" + key + "/" + std::to_string(i), "expected a whole number");
      out.push_back(a[i].get<int>());
    }
    return out;
  }
  std::vector<std::string> strings(const json& obj, const std::string& ptr, const char* key) const {
    std::vector<std::string> out;
    const json& a = array(obj, ptr, key);
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (!a[i].is_string()) refuse(file_, ptr + "/" + key + "/" + std::to_string(i), "expected a string");
      out.push_back(a[i].get<std::string>());
    }
    return out;
  }

 private:
  std::string file_;
};

// Built by appending: GCC 12 misreports a chain of + on a literal (-Wrestrict).
std::string inQuotes(std::string_view text) {
  std::string out = "\"";
  out.append(text);
  out += '"';
  return out;
}

json readJson(const fs::path& path, const char* what) {
  return JsonReader::parseDocument(readFile(path.string(), what), path.string());
}

// "tmsarch-results/N" -> N; 0 when the text is not of that form.
int formatVersion(const std::string& format, const std::string& prefix) {
  if (format.rfind(prefix, 0) != 0) return 0;
  int version = 0;
  const char* begin = format.data() + prefix.size();
  const char* end = format.data() + format.size();
  auto [stop, ec] = std::from_chars(begin, end, version);
  return ec == std::errc() && stop == end ? version : 0;
}

// A file of a newer format than this version reads is refused with both
// versions; one that names no format of its kind is not that file.
void checkFormat(const std::string& file, const std::string& format, const char* prefix, const char* ours) {
  const int version = formatVersion(format, prefix);
  if (version == 0)
    refuse(file, "/format", inQuotes(JsonReader::printable(format)) + " is not a " + std::string(prefix) + "N format");
  if (version > formatVersion(ours, prefix))
    refuse(file, "/format",
           "written by a newer tmsarch (format " + JsonReader::printable(format) + "; this version reads " + ours + ")",
           "open it with a newer tmsarch, or run the study again with this one");
}

void checkComplete(const fs::path& root, StudyResult& study) {
  const fs::path runPath = root / "run.json";
  if (!fs::is_regular_file(runPath))
    refuse(runPath.string(), "",
           "run.json is missing: the study has not finished writing this directory (it is still running, was "
           "stopped, or the directory was copied before it ended)",
           "wait for the study to finish, or run it again into this directory");
  const json run = readJson(runPath, "study run file");
  const Fields f(runPath.string());
  const json* complete = run.is_object() ? f.optionalMember(run, "complete") : nullptr;
  if (!complete || !complete->is_boolean() || !complete->get<bool>())
    refuse(runPath.string(), "/complete",
           "run.json does not say \"complete\": true: the study did not finish writing this directory",
           "wait for the study to finish, or run it again into this directory");
  if (const json* format = f.optionalMember(run, "format"))
    checkFormat(runPath.string(), format->is_string() ? format->get<std::string>() : format->dump(), "tmsarch-run/",
                kStudyRunFormat);
  if (const json* threads = f.optionalMember(run, "threads"); threads && threads->is_number_integer())
    study.threads = threads->get<int>();
  if (const json* e = f.optionalMember(run, "enumeration_elapsed_s"); e && e->is_number())
    study.enumeration.elapsed_s = e->get<double>();
  if (const json* timings = f.optionalMember(run, "timings"); timings && timings->is_array())
    for (const json& t : *timings)
      if (t.is_object() && t.contains("stage") && t["stage"].is_string() && t.contains("elapsed_s") &&
          t["elapsed_s"].is_number())
        study.timings.push_back({t["stage"].get<std::string>(), t["elapsed_s"].get<double>()});
}

// features.json (docs/method.md#explaining-the-front) is read by other
// tools; a file of a newer format means the directory is of a newer tmsarch.
void checkFeatures(const fs::path& root) {
  const fs::path path = root / "features.json";
  if (!fs::exists(path)) return;
  const json features = readJson(path, "features file");
  const Fields f(path.string());
  checkFormat(path.string(), f.string(features, "", "format"), "tmsarch-features/", kFeaturesFormat);
}

Project readProject(const fs::path& root) {
  const fs::path path = root / "project.json";
  if (!fs::is_regular_file(path))
    refuse(path.string(), "",
           "project.json is missing: the directory does not say which project the study ran on (an older "
           "tmsarch did not write it)",
           kRerun);
  return loadProject(path.string());
}

Complexity readComplexity(const Fields& f, const json& c, const std::string& ptr) {
  Complexity k;
  k.valves = static_cast<int>(f.integer(c, ptr, "valves"));
  k.tJunctions = static_cast<int>(f.integer(c, ptr, "t_junctions"));
  k.crossJunctions = static_cast<int>(f.integer(c, ptr, "cross_junctions"));
  k.factor = static_cast<int>(f.integer(c, ptr, "factor"));
  return k;
}

// Where a run's energy went (docs/method.md#metrics): the comparison and the
// report's Sankey figure read it.
EnergyBreakdown readBreakdown(const Fields& f, const json& b, const std::string& ptr) {
  EnergyBreakdown out;
  out.compressor_kWh = f.metric(b, ptr, "compressor_kWh");
  out.pumps_kWh = f.metric(b, ptr, "pumps_kWh");
  out.fans_kWh = f.metric(b, ptr, "fans_kWh");
  out.heaters_kWh = f.metric(b, ptr, "heaters_kWh");
  out.fromAmbient_kWh = f.metric(b, ptr, "from_ambient_kWh");
  out.drivetrainLoss_kWh = f.metric(b, ptr, "drivetrain_loss_kWh");
  out.batteryJoule_kWh = f.metric(b, ptr, "battery_joule_kWh");
  out.toCabin_kWh = f.metric(b, ptr, "to_cabin_kWh");
  out.toBattery_kWh = f.metric(b, ptr, "to_battery_kWh");
  out.ambientLoss_kWh = f.metric(b, ptr, "ambient_loss_kWh");
  return out;
}

// The per-mode metrics and group flows (docs/method.md#metrics) that explain
// differences between architectures; absent in files of older versions.
std::vector<ModeMetrics> readModeMetrics(const Fields& f, const json& s, const std::string& ptr) {
  std::vector<ModeMetrics> out;
  if (!s.is_object() || !s.contains("modes")) return out;
  const json& modes = f.array(s, ptr, "modes");
  for (std::size_t i = 0; i < modes.size(); ++i) {
    const std::string mp = ptr + "/modes/" + std::to_string(i);
    const json& j = modes[i];
    ModeMetrics m;
    m.mode = static_cast<int>(f.integer(j, mp, "mode"));
    m.duration_s = f.metric(j, mp, "duration_s");
    m.waste_Lpm = f.metric(j, mp, "waste_Lpm");
    m.cabinHeat_kWh = f.metric(j, mp, "cabin_heat_kWh");
    m.batteryHeat_kWh = f.metric(j, mp, "battery_heat_kWh");
    m.meanCop = f.metric(j, mp, "mean_cop");
    m.meanCondensing_C = f.metric(j, mp, "mean_condensing_C");
    m.meanEvaporating_C = f.metric(j, mp, "mean_evaporating_C");
    m.compressorRunning_s = f.metric(j, mp, "compressor_running_s");
    const json& groups = f.array(j, mp, "groups");
    for (std::size_t g = 0; g < groups.size(); ++g) {
      const std::string gp = mp + "/groups/" + std::to_string(g);
      GroupFlow flow;
      flow.components = f.strings(groups[g], gp, "components");
      flow.pump = f.string(groups[g], gp, "pump");
      flow.pumpFlow_Lpm = f.metric(groups[g], gp, "pump_flow_Lpm");
      flow.servedFlow_Lpm = f.metric(groups[g], gp, "served_flow_Lpm");
      flow.waste_Lpm = f.metric(groups[g], gp, "waste_Lpm");
      m.groups.push_back(std::move(flow));
    }
    out.push_back(std::move(m));
  }
  return out;
}

// Absent in files of older versions: no component then has a target.
ServiceMetrics readService(const Fields& f, const json& s, const std::string& ptr) {
  ServiceMetrics out;
  const json* service = f.optionalMember(s, "service");
  if (!service || service->is_null()) return out;
  for (ServiceComponent c : kServiceComponents) {
    const std::string key(serviceComponentKey(c));
    const json* x = f.optionalMember(*service, key.c_str());
    if (!x || x->is_null()) continue;
    const std::string xp = ptr + "/service/" + key;
    ComponentService& to = out.of(c);
    to.applies = true;
    to.reachTime_s = f.optionalNumber(*x, xp, "reach_time_s");
    to.deficit_Kh = f.metric(*x, xp, "deficit_Kh");
    to.finalDistance_K = f.metric(*x, xp, "final_distance_K");
  }
  return out;
}

ScenarioResult readScenario(const Project& project, const Fields& f, const json& s, const std::string& ptr,
                            const std::string& file) {
  ScenarioResult r;
  r.scenario = f.string(s, ptr, "name");
  const Scenario* defined = project.findScenario(r.scenario);
  if (!defined)
    refuse(file, ptr + "/name",
           "scenario \"" + r.scenario + "\" is not in project.json: the results are of a different project", kRerun);
  const std::string kind = f.string(s, ptr, "kind");
  const auto* known = std::find_if(std::begin(schema::kScenarioKinds), std::end(schema::kScenarioKinds),
                                   [&](const schema::EnumName& e) { return kind == e.name; });
  if (known == std::end(schema::kScenarioKinds)) refuse(file, ptr + "/kind", "expected \"fixed\" or \"dynamic\"");
  r.kind = static_cast<Scenario::Kind>(known->value);
  if (r.kind == Scenario::Kind::Fixed) r.mode = static_cast<int>(f.integer(s, ptr, "mode"));
  const std::string status = f.string(s, ptr, "status");
  if (status != "ok" && status != "failed") refuse(file, ptr + "/status", "expected \"ok\" or \"failed\"");
  r.ok = status == "ok";
  r.error = f.optionalString(s, ptr, "error").value_or("");
  for (const ScenarioResultNumber& n : scenarioResultNumbers()) {
    const std::string key(n.key);
    if (n.absentInOlderFiles && !f.optionalMember(s, key.c_str())) continue;
    r.*n.member = f.metric(s, ptr, key.c_str());
  }
  r.tHeat_s = f.optionalNumber(s, ptr, "t_heat_s");
  r.modesVisited = f.integers(s, ptr, "modes_visited");
  if (const json* b = f.optionalMember(s, "breakdown"); b && !b->is_null())
    r.breakdown = readBreakdown(f, *b, ptr + "/breakdown");
  r.modes = readModeMetrics(f, s, ptr);
  r.service = readService(f, s, ptr);
  return r;
}

// The robust front of one architecture (docs/method.md#robust-front).
Robustness readRobustness(const Fields& f, const json& o, const std::string& ptr) {
  Robustness r;
  r.samples = static_cast<int>(f.integer(o, ptr, "samples"));
  r.onFront = static_cast<int>(f.integer(o, ptr, "on_front"));
  r.probability = f.number(o, ptr, "p_pareto");
  r.withObjective = static_cast<int>(f.integer(o, ptr, "samples_with_objective"));
  r.mean = f.optionalNumber(o, ptr, "objective_mean");
  r.stdDev = f.optionalNumber(o, ptr, "objective_std");
  r.p5 = f.optionalNumber(o, ptr, "objective_p5");
  r.p95 = f.optionalNumber(o, ptr, "objective_p95");
  return r;
}

ArchitectureResult readArchitecture(const Project& project, const Fields& f, const json& a, const std::string& ptr,
                                    const fs::path& root, const std::string& file) {
  ArchitectureResult r;
  const std::string id = f.string(a, ptr, "id");
  if (id.empty() || id.find_first_of("/\\") != std::string::npos || id == "." || id == "..")
    refuse(file, ptr + "/id", inQuotes(JsonReader::printable(id)) + " is not an architecture id");
  const fs::path archPath = root / "architectures" / (id + ".json");
  if (!fs::is_regular_file(archPath))
    refuse(archPath.string(), "", "the architecture file of " + id + " listed in results.json is missing", kRerun);
  r.arch = loadArchitecture(project, archPath.string());
  if (r.arch.id != id)
    refuse(archPath.string(), "/id", "the file holds architecture \"" + r.arch.id + "\", not " + id, kRerun);
  const Complexity listed = readComplexity(f, f.member(a, ptr, "complexity"), ptr + "/complexity");
  if (listed.factor != r.arch.complexity.factor || listed.valves != r.arch.complexity.valves)
    refuse(file, ptr + "/complexity",
           "the complexity of " + id + " differs from architectures/" + id + ".json: the files are of two studies",
           kRerun);
  r.verified = f.boolean(a, ptr, "verified");
  const json& verification = f.member(a, ptr, "verification");
  const json& issues = f.array(verification, ptr + "/verification", "issues");
  for (std::size_t i = 0; i < issues.size(); ++i) {
    const std::string ip = ptr + "/verification/issues/" + std::to_string(i);
    r.verification.issues.push_back(
        {static_cast<int>(f.integer(issues[i], ip, "mode")), f.string(issues[i], ip, "reason")});
  }
  r.error = f.optionalString(a, ptr, "error").value_or("");
  r.objective = f.optionalNumber(a, ptr, "objective");
  if (r.objective) {
    r.terms.energy_kWh = f.number(a, ptr, "objective_energy_kWh");
    r.terms.tHeat_s = f.number(a, ptr, "objective_t_heat_s");
  }
  r.pareto = f.boolean(a, ptr, "pareto");
  // Absent in files written before objectives were saved: they ranked by
  // Eq. 9, so the paper's objective and front are the file's own.
  if (const json* values = f.optionalMember(a, "objective_terms"); values && values->is_array())
    for (std::size_t k = 0; k < values->size(); ++k) {
      if (!(*values)[k].is_number()) refuse(file, ptr + "/objective_terms/" + std::to_string(k), "expected a number");
      r.terms.values.push_back((*values)[k].get<double>());
    }
  r.paperObjective = f.optionalMember(a, "paper_objective") ? f.optionalNumber(a, ptr, "paper_objective") : r.objective;
  r.paperPareto = f.optionalMember(a, "paper_pareto") ? f.boolean(a, ptr, "paper_pareto") : r.pareto;
  const json& scenarios = f.array(a, ptr, "scenarios");
  for (std::size_t i = 0; i < scenarios.size(); ++i)
    r.scenarios.push_back(readScenario(project, f, scenarios[i], ptr + "/scenarios/" + std::to_string(i), file));
  // A screened study says how far each architecture got; an unscreened one
  // ran every scenario of every verified architecture
  // (docs/method.md#screening).
  const bool screened = f.optionalMember(a, "stage") != nullptr;
  const std::optional<std::string> stage = screened ? f.optionalString(a, ptr, "stage") : std::nullopt;
  if (!stage) {
    r.stage = r.verified && !r.scenarios.empty() ? StudyStage::Full : StudyStage::NotSimulated;
  } else if (*stage == "full") {
    r.stage = StudyStage::Full;
  } else if (*stage == "screened") {
    r.stage = StudyStage::Screened;
  } else if (*stage == "not simulated") {
    r.stage = StudyStage::NotSimulated;
  } else {
    refuse(file, ptr + "/stage",
           "unknown stage " + inQuotes(JsonReader::printable(*stage)) + " (screened, full or not simulated)");
  }
  if (f.optionalMember(a, "screen_rank"))
    if (const std::optional<double> rank = f.optionalNumber(a, ptr, "screen_rank"))
      r.screenRank = static_cast<int>(*rank);
  if (f.optionalMember(a, "stage_reason")) r.stageReason = f.optionalString(a, ptr, "stage_reason").value_or("");
  if (const json* robust = f.optionalMember(a, "robustness"); robust && !robust->is_null())
    r.robustness = readRobustness(f, *robust, ptr + "/robustness");
  return r;
}

// A quantity from its label in results.json (tunableLabel): "pump_head mode
// 1 LCC" or a setpoint's kind name.
std::optional<TunableQuantity> quantityFromLabel(const std::string& label) {
  const std::size_t space = label.find(' ');
  const std::optional<TunableKind> kind = tunableKindFromName(label.substr(0, space));
  if (!kind) return std::nullopt;
  TunableQuantity q;
  q.kind = *kind;
  if (*kind != TunableKind::PumpHead) return space == std::string::npos ? std::optional(q) : std::nullopt;
  const std::string_view rest = std::string_view(label).substr(std::min(space, label.size()));
  constexpr std::string_view kMode = " mode ";
  if (!rest.starts_with(kMode)) return std::nullopt;
  const char* digits = rest.data() + kMode.size();
  auto [end, ec] = std::from_chars(digits, rest.data() + rest.size(), q.mode);
  if (ec != std::errc() || end == rest.data() + rest.size() || *end != ' ') return std::nullopt;
  q.pump = std::string(end + 1, rest.data() + rest.size());
  // Only what tunableLabel writes: no sign, no leading zero, a pump named.
  return !q.pump.empty() && tunableLabel(q) == label ? std::optional(q) : std::nullopt;
}

// The values of one candidate, an object by label, in the order of the
// stage's quantities (the order tuning used; JSON objects keep none).
std::vector<double> tunedValues(const Fields& f, const json& a, const std::string& ptr, const char* key,
                                const std::vector<std::string>& labels) {
  std::vector<double> out;
  for (const std::string& label : labels)
    out.push_back(f.number(f.member(a, ptr, key), ptr + "/" + key, label.c_str()));
  return out;
}

// The tuning stage (docs/method.md#tuning) as ResultsFiles wrote it: an
// architecture whose tuning failed has no objectives in the file, so its
// objectives read as 0, as for one whose nominal run failed.
void readTuning(const Fields& f, const json& t, StudyResult& study, const std::string& file) {
  const std::string tp = "/tuning";
  TuningSummary& s = study.tuning;
  s.ran = true;
  s.settings.enabled = true;  // the stage runs only when asked to
  s.settings.budget = static_cast<int>(f.integer(t, tp, "budget"));
  s.settings.ranksBeyondFront = static_cast<int>(f.integer(t, tp, "ranks_beyond_front"));
  std::vector<std::string> order;
  const json& quantities = f.array(t, tp, "quantities");
  for (std::size_t i = 0; i < quantities.size(); ++i) {
    const std::string qp = tp + "/quantities/" + std::to_string(i);
    const std::string label = f.string(quantities[i], qp, "quantity");
    std::optional<TunableQuantity> q = quantityFromLabel(label);
    if (!q) refuse(file, qp + "/quantity", inQuotes(JsonReader::printable(label)) + " is not a tunable quantity");
    q->lower = f.number(quantities[i], qp, "lower");
    q->upper = f.number(quantities[i], qp, "upper");
    q->nominal = f.optionalNumber(quantities[i], qp, "nominal");
    s.settings.quantities.push_back(*q);
    order.push_back(label);
  }
  s.candidates = static_cast<int>(f.integer(t, tp, "candidates"));
  s.simulations = f.integer(t, tp, "simulations");
  s.entered = f.strings(t, tp, "entered_front");
  s.left = f.strings(t, tp, "left_front");
  auto rowOf = [&](const std::string& id, const std::string& where) -> ArchitectureResult& {
    for (ArchitectureResult& r : study.architectures)
      if (r.arch.id == id) return r;
    refuse(file, where, "architecture " + inQuotes(JsonReader::printable(id)) + " is not in the study");
  };
  for (const std::string& id : f.strings(t, tp, "tuned_front")) rowOf(id, tp + "/tuned_front").tunedPareto = true;
  const json& archs = f.array(t, tp, "architectures");
  for (std::size_t i = 0; i < archs.size(); ++i) {
    const std::string ap = tp + "/architectures/" + std::to_string(i);
    const json& a = archs[i];
    ArchitectureResult& r = rowOf(f.string(a, ap, "id"), ap + "/id");
    ArchitectureTuning out;
    for (const std::string& label : order)
      if (f.member(a, ap, "tuned_values").contains(label)) out.labels.push_back(label);
    if (out.labels.size() != f.member(a, ap, "tuned_values").size())
      refuse(file, ap + "/tuned_values", "a value of a quantity the stage did not tune");
    out.nominal = tunedValues(f, a, ap, "nominal_values", out.labels);
    out.tuned = tunedValues(f, a, ap, "tuned_values", out.labels);
    out.error = f.optionalString(a, ap, "error").value_or("");
    if (out.error.empty()) {
      out.nominalObjective = f.number(a, ap, "nominal_objective");
      out.tunedObjective = f.number(a, ap, "tuned_objective");
      for (std::size_t k = 0; k < f.array(a, ap, "tuned_terms").size(); ++k) {
        const json& v = a["tuned_terms"][k];
        if (!v.is_number()) refuse(file, ap + "/tuned_terms/" + std::to_string(k), "expected a number");
        out.tunedTerms.values.push_back(v.get<double>());
      }
      // Absent in files written before they were saved.
      if (f.optionalMember(a, "tuned_energy_kWh")) {
        out.tunedTerms.energy_kWh = f.number(a, ap, "tuned_energy_kWh");
        out.tunedTerms.tHeat_s = f.number(a, ap, "tuned_t_heat_s");
        out.tunedTerms.notReached = static_cast<int>(f.integer(a, ap, "tuned_not_reached"));
      }
    }
    out.evaluations = static_cast<int>(f.integer(a, ap, "evaluations"));
    out.simulatedEvaluations = static_cast<int>(f.integer(a, ap, "simulated_evaluations"));
    out.stop = f.string(a, ap, "stop");
    r.tuning = std::move(out);
  }
}

// The splitter of one CSV line: fields may be quoted with "" for a quote.
std::vector<std::string> csvFields(std::string_view line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        out.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        out.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

void readTimeSeries(StudyResult& study, const fs::path& root, const StudyDirectoryOptions& options) {
  const fs::path dir = root / "timeseries";
  std::vector<std::pair<ScenarioResult*, fs::path>> files;
  for (ArchitectureResult& r : study.architectures)
    for (ScenarioResult& s : r.scenarios) files.emplace_back(&s, dir / timeSeriesFileName(r.arch.id, s.scenario));
  const auto total = static_cast<std::int64_t>(files.size()) + 1;
  if (options.progress) options.progress(1, total);
  // A study run with --timeseries none writes no series at all; a directory
  // with some series but not all is incomplete.
  bool any = false;
  for (const auto& [s, path] : files) any = any || fs::is_regular_file(path);
  if (!any) {
    if (options.progress) options.progress(total, total);
    return;
  }
  for (const auto& [s, path] : files)
    if (s->ok && !fs::is_regular_file(path))
      refuse(path.string(), "", "the time series of " + s->scenario + " is missing", kRerun);
  std::int64_t done = 1;
  std::mutex mutex;
  std::exception_ptr failure;
  parallelFor(
      files.size(), options.threads,
      [&](std::size_t i) {
        try {
          if (fs::is_regular_file(files[i].second))
            files[i].first->series =
                parseTimeSeriesCsv(readFile(files[i].second.string(), "time series"), files[i].second.string());
        } catch (...) {
          std::lock_guard lock(mutex);
          if (!failure) failure = std::current_exception();
        }
        // Files end on several workers: counted and reported under one
        // lock, so that the reports arrive in increasing order.
        std::lock_guard lock(mutex);
        if (options.progress) options.progress(++done, total);
      },
      nullptr);
  if (failure) std::rethrow_exception(failure);
}

}  // namespace

TimeSeries parseTimeSeriesCsv(std::string_view text, const std::string& file) {
  TimeSeries series;
  std::size_t start = 0;
  int lineNumber = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    start = end + 1;
    ++lineNumber;
    if (lineNumber == 1) {
      for (const std::string& header : csvFields(line)) series.columns.push_back(columnFromHeader(header));
      continue;
    }
    if (line.empty()) continue;
    std::vector<double> row;
    row.reserve(series.columns.size());
    std::size_t p = 0;
    while (true) {
      const std::size_t comma = std::min(line.find(',', p), line.size());
      const std::string_view field = line.substr(p, comma - p);
      double v = std::numeric_limits<double>::quiet_NaN();
      if (!field.empty()) {
        auto [stop, ec] = std::from_chars(field.data(), field.data() + field.size(), v);
        if (ec != std::errc() || stop != field.data() + field.size())
          refuse(file, "line " + std::to_string(lineNumber),
                 inQuotes(JsonReader::printable(field)) + " in column " + std::to_string(row.size() + 1) +
                     " is not a number",
                 kRerun);
      }
      row.push_back(v);
      if (comma == line.size()) break;
      p = comma + 1;
    }
    if (row.size() != series.columns.size())
      refuse(file, "line " + std::to_string(lineNumber),
             std::to_string(row.size()) + " values for " + std::to_string(series.columns.size()) + " columns", kRerun);
    series.rows.push_back(std::move(row));
  }
  if (lineNumber == 0) refuse(file, "line 1", "the time series file is empty", kRerun);
  return series;
}

LoadedStudy readStudyDirectory(const std::string& dir, const StudyDirectoryOptions& options) {
  const fs::path root(dir);
  if (!fs::is_directory(root))
    refuse(dir, "", "not a study directory (it does not exist or is not a directory)",
           "choose the directory given to tmsarch-cli study --out");
  LoadedStudy out;
  out.directory = dir;
  StudyResult& study = out.study;
  checkComplete(root, study);

  const fs::path resultsPath = root / "results.json";
  if (!fs::is_regular_file(resultsPath))
    refuse(resultsPath.string(), "", "results.json is missing although run.json says the study is complete", kRerun);
  const json results = readJson(resultsPath, "study results");
  const std::string file = resultsPath.string();
  const Fields f(file);
  const std::string format = f.string(results, "", "format");
  const int version = formatVersion(format, "tmsarch-results/");
  const int ours = formatVersion(kStudyResultsFormat, "tmsarch-results/");
  if (version == 0) refuse(file, "/format", inQuotes(format) + " is not a tmsarch results format");
  if (version > ours)
    refuse(file, "/format",
           "written by a newer tmsarch (format " + format + "; this version reads " + kStudyResultsFormat + ")",
           "open it with a newer tmsarch, or run the study again with this one");

  checkFeatures(root);
  out.project = readProject(root);
  const std::string projectName = f.string(results, "", "project");
  if (projectName != out.project.name)
    refuse(file, "/project",
           "results.json is of project \"" + projectName + "\" but project.json is \"" + out.project.name +
               "\": the files are of two studies",
           kRerun);

  const json& settings = f.member(results, "", "study");
  study.settings = out.project.study;
  study.settings.sequences = static_cast<int>(f.integer(settings, "/study", "sequences"));
  const json& seed = f.member(settings, "/study", "seed");
  if (!seed.is_number_unsigned() && !(seed.is_number_integer() && seed.get<std::int64_t>() >= 0))
    refuse(file, "/study/seed", "expected a non-negative whole number");
  study.settings.seed = seed.get<std::uint64_t>();
  const std::string policy = f.string(settings, "/study", "policy");
  const auto parsedPolicy = policyFromName(policy);
  if (!parsedPolicy) refuse(file, "/study/policy", "unknown policy \"" + policy + "\"");
  study.settings.policy = *parsedPolicy;
  study.settings.exhaustive = f.boolean(settings, "/study", "exhaustive");
  // results.json, not the project, says whether the run was screened (a
  // command-line --screen overrides the project).
  const json* screen = f.optionalMember(settings, "screen");
  study.settings.screen = screen && screen->is_number_integer() ? screen->get<int>() : 0;
  // Likewise for the robust front (a command-line --uncertainty overrides it).
  study.uncertainty = UncertaintySettings{};
  if (const json* u = f.optionalMember(settings, "uncertainty")) {
    const std::string up = "/study/uncertainty";
    study.uncertainty.samples = static_cast<int>(f.integer(*u, up, "samples"));
    const json& useed = f.member(*u, up, "seed");
    if (!useed.is_number_unsigned() && !(useed.is_number_integer() && useed.get<std::int64_t>() >= 0))
      refuse(file, up + "/seed", "expected a non-negative whole number");
    study.uncertainty.seed = useed.get<std::uint64_t>();
    const json& spreads = f.member(*u, up, "spreads");
    for (const auto& field : schema::kSpreadFields)
      study.uncertainty.spreads.*field.member = f.number(spreads, up + "/spreads", field.key);
  }

  const json& objective = f.member(results, "", "objective");
  const json& objectiveScenarios = f.array(objective, "/objective", "scenarios");
  for (std::size_t i = 0; i < objectiveScenarios.size(); ++i) {
    if (!objectiveScenarios[i].is_string())
      refuse(file, "/objective/scenarios/" + std::to_string(i), "expected a scenario name");
    study.objective.scenarios.push_back(objectiveScenarios[i].get<std::string>());
  }
  study.objective.maxEnergy_kWh = f.number(objective, "/objective", "max_energy_kWh");
  // The objective as run; a file without it ranked by the paper's Eq. 9.
  if (const json* spec = f.optionalMember(objective, "spec")) {
    JsonReader reader(file);
    study.objective.spec = readObjective(reader, *spec, "/objective/spec");
    if (!reader.diagnostics().empty())
      refuse(file, reader.diagnostics().front().where, reader.diagnostics().front().message);
  }
  if (const json* refs = f.optionalMember(objective, "references"); refs && refs->is_array())
    for (std::size_t k = 0; k < refs->size(); ++k) {
      if (!(*refs)[k].is_number()) refuse(file, "/objective/references/" + std::to_string(k), "expected a number");
      study.objective.references.push_back((*refs)[k].get<double>());
    }
  if (const json* note = f.optionalMember(objective, "note"); note && note->is_string())
    study.objective.note = note->get<std::string>();
  study.objective.maxTHeat_s = f.number(objective, "/objective", "max_t_heat_s");

  const json& enumeration = f.member(results, "", "enumeration");
  study.enumeration.sequencesExplored = f.integer(enumeration, "/enumeration", "sequences_explored");
  study.enumeration.statesExplored = f.integer(enumeration, "/enumeration", "states_explored");
  study.enumeration.completed = f.boolean(enumeration, "/enumeration", "completed");
  const json& discovery = f.array(enumeration, "/enumeration", "discovery");
  for (std::size_t i = 0; i < discovery.size(); ++i) {
    const json& p = discovery[i];
    if (!p.is_array() || p.size() != 2 || !p[0].is_number_integer() || !p[1].is_number_integer())
      refuse(file, "/enumeration/discovery/" + std::to_string(i), "expected [explored, unique]");
    study.enumeration.discovery.push_back({p[0].get<std::int64_t>(), p[1].get<std::int64_t>()});
  }
  study.cancelled = f.boolean(results, "", "cancelled");

  const json& archs = f.array(results, "", "architectures");
  std::set<std::string> ids;
  for (std::size_t i = 0; i < archs.size(); ++i) {
    const std::string ptr = "/architectures/" + std::to_string(i);
    ArchitectureResult r = readArchitecture(out.project, f, archs[i], ptr, root, file);
    if (!ids.insert(r.arch.id).second) refuse(file, ptr + "/id", "architecture " + r.arch.id + " is listed twice");
    if (r.objective)
      if (auto terms = objectiveTerms(out.project, study.objective, r.scenarios))
        r.terms.notReached = terms->notReached;
    study.architectures.push_back(std::move(r));
  }
  const std::size_t listed = static_cast<std::size_t>(f.integer(enumeration, "/enumeration", "unique_architectures"));
  if (listed != study.architectures.size())
    refuse(file, "/enumeration/unique_architectures",
           std::to_string(listed) + " architectures announced but " + std::to_string(study.architectures.size()) +
               " listed");

  if (const json* tuning = f.optionalMember(results, "tuning"); tuning && !tuning->is_null())
    readTuning(f, *tuning, study, file);

  if (options.timeSeries)
    readTimeSeries(study, root, options);
  else if (options.progress)
    options.progress(1, 1);
  return out;
}

}  // namespace tmsarch
