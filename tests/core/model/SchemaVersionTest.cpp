// The project file's key set is recorded per schema version
// (tests/data/schema/project-v<N>.keys, docs/file-formats.md): a change of
// the schema (a key added, removed or renamed, a component parameter, an
// enumeration value) without a new version fails here.
//
// After a deliberate change, regenerate the record with
//   TMSARCH_WRITE_SCHEMA_KEYS=1 build/tests/core/model/test_model --gtest_filter='SchemaVersion.*'
// An addition in the release that is still being made joins the current
// version; any other change raises Project::kSchemaVersion, adds a migration
// step (core/model/ProjectMigration.cpp) and a line in docs/file-formats.md.

#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/model/ComponentKinds.h"
#include "core/model/ProjectFile.h"
#include "core/model/ProjectSchema.h"

namespace tmsarch {
namespace {

using nlohmann::ordered_json;

// Every key path of `j`, array elements as "*"; component parameters are
// listed per kind from the kind tables instead.
void walk(const ordered_json& j, const std::string& path, std::set<std::string>& out) {
  if (j.is_object()) {
    for (const auto& [key, value] : j.items()) {
      const std::string p = path + "/" + key;
      out.insert(p);
      if (key == "params" && path.rfind("/components/*", 0) == 0) continue;
      walk(value, p, out);
    }
  } else if (j.is_array()) {
    for (const auto& e : j) walk(e, path + "/*", out);
  }
}

// A project that writes every optional part of the file.
Project everything() {
  Project p = defaultProject();
  p.uncertainty.samples = 7;
  p.brushes.push_back({"objective", 0, 1});
  p.study.screen = 5;
  p.tuning.quantities[0].nominal = 0.9;
  p.modes[0].conditions.ambient_C = {-10, 10};
  p.modes[0].conditions.battery_C = {-10, 10};
  p.modes[0].conditions.drivetrain_C = {-10, 10};
  return p;
}

std::set<std::string> currentKeys() {
  std::set<std::string> keys;
  walk(ordered_json::parse(serializeProject(everything())), "", keys);
  for (ComponentKind kind : allKinds())
    for (const ParameterSpec& spec : kindParameters(kind))
      keys.insert("/components/*/params[" + std::string(kindName(kind)) + "]/" + std::string(spec.name));
  auto names = [&](const char* what, const auto& table) {
    for (const auto& e : table) keys.insert(std::string("enum ") + what + " = " + e.name);
  };
  names("season", schema::kSeasons);
  names("vehicle", schema::kVehicleStates);
  names("cabin", schema::kCabinNeeds);
  names("action", schema::kActions);
  names("scenario kind", schema::kScenarioKinds);
  names("policy", schema::kPolicies);
  keys.insert("enum pump side = inlet");
  keys.insert("enum pump side = outlet");
  for (ComponentKind kind : allKinds()) keys.insert("enum component kind = " + std::string(kindName(kind)));
  for (const char* metric : schema::kBrushMetricKeys) keys.insert(std::string("enum brush metric = ") + metric);
  return keys;
}

std::string recordPath(int version) {
  return std::string(TMSARCH_TEST_DATA_DIR) + "/schema/project-v" + std::to_string(version) + ".keys";
}

TEST(SchemaVersion, KeySetIsTheOneRecordedForTheCurrentVersion) {
  const std::set<std::string> now = currentKeys();
  const std::string path = recordPath(Project::kSchemaVersion);
  if (std::getenv("TMSARCH_WRITE_SCHEMA_KEYS")) {
    std::ofstream out(path);
    for (const std::string& k : now) out << k << "\n";
    ASSERT_TRUE(out.good()) << "cannot write " << path;
    std::cout << "wrote " << now.size() << " keys to " << path << "\n";
    return;
  }
  std::ifstream in(path);
  ASSERT_TRUE(in) << "no key set is recorded for schema version " << Project::kSchemaVersion << " (" << path
                  << "); record it with TMSARCH_WRITE_SCHEMA_KEYS=1 test_model --gtest_filter='SchemaVersion.*'";
  std::set<std::string> recorded;
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) recorded.insert(line);
  std::ostringstream diff;
  for (const std::string& k : now)
    if (!recorded.count(k)) diff << "  added:   " << k << "\n";
  for (const std::string& k : recorded)
    if (!now.count(k)) diff << "  removed: " << k << "\n";
  EXPECT_TRUE(diff.str().empty())
      << "the project schema changed but Project::kSchemaVersion is still " << Project::kSchemaVersion << ":\n"
      << diff.str()
      << "raise Project::kSchemaVersion and add a migration step in core/model/ProjectMigration.cpp and a line in "
         "docs/file-formats.md (an addition in the release still being made joins the current version); then "
         "record the key set with TMSARCH_WRITE_SCHEMA_KEYS=1 test_model --gtest_filter='SchemaVersion.*'";
}

}  // namespace
}  // namespace tmsarch
