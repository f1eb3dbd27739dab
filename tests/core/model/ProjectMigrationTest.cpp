// Files of every earlier release open (docs/file-formats.md): the default
// projects and an architecture file from this repository's history, kept
// byte for byte under tests/data/history.

#include <cmath>
#include <set>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/model/ArchitectureFile.h"
#include "core/model/AtomicFile.h"
#include "core/model/ProjectFile.h"

namespace tmsarch {
namespace {

std::string historyPath(const std::string& name) {
  return std::string(TMSARCH_TEST_DATA_DIR) + "/history/" + name;
}

const Diagnostic* warningAt(const ProjectMigration& m, const std::string& where) {
  for (const Diagnostic& d : m.warnings)
    if (d.where == where) return &d;
  return nullptr;
}

// cb8bbc9's default project: the 11 keys version 2 replaced and the
// second-law efficiency version 3 replaced are each mapped or dropped with a
// warning at its pointer, and the result is a valid project of the current
// version.
TEST(ProjectMigration, DefaultProjectOfCb8bbc9MapsEveryReplacedKey) {
  const std::string path = historyPath("default-project-cb8bbc9.json");
  ProjectMigration m;
  const Project p = loadProject(path, &m);
  EXPECT_EQ(m.fromVersion, 1);
  EXPECT_TRUE(m.migrated());
  const std::set<std::string> expected{
      "/components/3/params/thermal_mass_J_per_K",   "/components/5/params/ua_standstill_W_per_K",
      "/components/5/params/ua_120kmh_W_per_K",      "/components/6/params/ua_standstill_W_per_K",
      "/components/6/params/ua_120kmh_W_per_K",      "/parameters/heat_pump/condenser_approach_K",
      "/parameters/heat_pump/evaporator_approach_K", "/parameters/heat_pump/max_cop",
      "/parameters/control/charge_kp_per_K",         "/parameters/control/charge_ti_s",
      "/parameters/control/charge_supply_C",         "/parameters/heat_pump/second_law_efficiency"};
  std::set<std::string> found;
  for (const Diagnostic& d : m.warnings) {
    found.insert(d.where);
    EXPECT_EQ(d.file, path);
    const bool second = d.where == "/parameters/heat_pump/second_law_efficiency";
    EXPECT_EQ(d.message.rfind(second ? "schema version 2: " : "schema version 1: ", 0), 0u) << d.message;
    EXPECT_NE(d.fix.find("tmsarch-cli validate --upgrade"), std::string::npos) << d.fix;
  }
  EXPECT_EQ(found, expected);

  // Thermal mass -> mass x specific heat: the same heat capacity.
  const Component& bat = p.components[3];
  EXPECT_NEAR(bat.param("pack_mass_kg") * bat.param("specific_heat_J_per_kgK"), 700000.0, 1e-6);
  EXPECT_NE(warningAt(m, "/components/3/params/thermal_mass_J_per_K")->message.find("\"pack_mass_kg\" = 736.8"),
            std::string::npos);
  // Radiator: UA 400 W/K at standstill and 1200 W/K at 120 km/h, both kept.
  const Component& rad = p.components[5];
  EXPECT_DOUBLE_EQ(rad.param("ua_nominal_W_per_K"), 400.0);
  const double fan = rad.param("fan_air_kg_per_s");
  EXPECT_DOUBLE_EQ(rad.param("air_nominal_kg_per_s"), fan);
  const double ram = 1.2 * rad.param("ram_area_m2") * 120.0 / 3.6;
  const double ua120 = 400.0 * std::pow(std::sqrt(fan * fan + ram * ram) / fan, rad.param("ua_air_exponent"));
  EXPECT_NEAR(ua120, 1200.0, 1e-9);
  // Renamed control keys keep their values.
  EXPECT_DOUBLE_EQ(p.parameters.control.battery_kp_per_K, 0.1);
  EXPECT_DOUBLE_EQ(p.parameters.control.battery_ti_s, 60.0);
  EXPECT_DOUBLE_EQ(p.parameters.control.battery_heat_supply_C, 40.0);
  // Dropped keys say what is used instead.
  EXPECT_NE(warningAt(m, "/parameters/heat_pump/max_cop")->message.find("min_lift_K = 5 K"), std::string::npos);
  EXPECT_NE(warningAt(m, "/parameters/heat_pump/condenser_approach_K")->message.find("refrigerant_ua_W_per_K"),
            std::string::npos);
}

// Saving the migrated project writes the current version, which reads back
// with no warning and as the same project.
TEST(ProjectMigration, MigratedSaveReadsWithoutWarnings) {
  const Project old = loadProject(historyPath("default-project-cb8bbc9.json"));
  const std::string text = serializeProject(old);
  EXPECT_NE(text.find("\"schema_version\": 3"), std::string::npos);
  ProjectMigration m;
  const Project again = parseProject(text, "new.json", &m);
  EXPECT_FALSE(m.migrated());
  EXPECT_TRUE(m.warnings.empty());
  EXPECT_EQ(again, old);
}

// Every default project of the history opens; the ones written after the
// device models changed (1124705) but still saying version 1 need no mapping.
TEST(ProjectMigration, EveryHistoricDefaultProjectOpens) {
  const struct {
    const char* file;
    std::size_t warnings;
    int version;
  } kFiles[] = {{"default-project-35c4b49.json", 12, 1}, {"default-project-d01f047.json", 12, 1},
                {"default-project-cb8bbc9.json", 12, 1}, {"default-project-1124705.json", 1, 1},
                {"default-project-101a559.json", 1, 1},  {"project-a92da56-two-battery-packs.json", 1, 1},
                {"default-project-15210d0.json", 1, 2}};
  for (const auto& f : kFiles) {
    ProjectMigration m;
    const Project p = loadProject(historyPath(f.file), &m);
    EXPECT_EQ(m.fromVersion, f.version) << f.file;
    EXPECT_EQ(m.warnings.size(), f.warnings) << f.file;
    EXPECT_FALSE(p.components.empty());
    // The lenient loader (the GUI's) migrates the same way.
    const LoadedProject loaded = loadProjectForEditing(historyPath(f.file));
    EXPECT_EQ(loaded.migration.warnings.size(), f.warnings) << f.file;
    EXPECT_TRUE(loaded.problems.empty()) << f.file;
  }
}

// Version 2 -> 3: the last default project of version 2 maps its second-law
// efficiency 0.40 (the former default) onto the new default compressor and
// is otherwise the default project of today; a file's own efficiency scales
// the peak isentropic efficiency by its ratio to 0.40.
TEST(ProjectMigration, SecondLawEfficiencyBecomesTheIsentropicPeak) {
  ProjectMigration m;
  const Project p = loadProject(historyPath("default-project-15210d0.json"), &m);
  EXPECT_EQ(m.fromVersion, 2);
  ASSERT_EQ(m.warnings.size(), 1u);
  EXPECT_EQ(m.warnings[0].where, "/parameters/heat_pump/second_law_efficiency");
  EXPECT_NE(m.warnings[0].message.find("\"isentropic_efficiency\" = 0.665"), std::string::npos)
      << m.warnings[0].message;
  EXPECT_EQ(p.parameters.heatPump, defaultProject().parameters.heatPump);

  auto doc = nlohmann::json::parse(readFile(historyPath("default-project-15210d0.json")));
  doc["parameters"]["heat_pump"]["second_law_efficiency"] = 0.3;
  ProjectMigration scaled;
  const Project q = projectFromJson(doc, "scaled.json", &scaled);
  EXPECT_NEAR(q.parameters.heatPump.isentropic_efficiency, 0.665 * 0.3 / 0.4, 1e-12);
  doc["parameters"]["heat_pump"]["second_law_efficiency"] = 0.9;
  EXPECT_DOUBLE_EQ(projectFromJson(doc, "capped.json").parameters.heatPump.isentropic_efficiency, 1.0);
}

TEST(ProjectMigration, HistoricArchitectureFileOpensWithItsProject) {
  const Project p = loadProject(historyPath("project-a92da56-two-battery-packs.json"));
  const Architecture a = loadArchitecture(p, historyPath("architecture-a92da56-two-packs-arch-028.json"));
  EXPECT_EQ(a.id, "arch-028");
  EXPECT_FALSE(a.lines.empty());
}

// A newer version is refused with the version found and the ones read.
TEST(ProjectMigration, NewerVersionIsRefusedWithFoundAndSupported) {
  auto doc = nlohmann::json::parse(defaultProjectText());
  doc["schema_version"] = 4;
  try {
    projectFromJson(doc, "new.json");
    FAIL() << "a newer version was read";
  } catch (const InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    const Diagnostic& d = e.diagnostics()[0];
    EXPECT_EQ(d.file, "new.json");
    EXPECT_EQ(d.where, "/schema_version");
    EXPECT_EQ(d.message, "schema version 4 is not supported: the file was written by a newer tmsarch");
    EXPECT_EQ(d.fix, "this version of tmsarch reads schema versions 1 to 3; open the file with a newer tmsarch");
  }
  doc["schema_version"] = 0;
  try {
    projectFromJson(doc, "zero.json");
    FAIL() << "version 0 was read";
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostics()[0].message, "schema version 0 is not supported");
  }
}

// A version 1 file that gives both an old key and its replacement keeps the
// replacement and says that the old value was dropped.
TEST(ProjectMigration, OldAndNewKeyTogetherKeepTheNewOne) {
  auto doc = nlohmann::json::parse(defaultProjectText());
  doc["schema_version"] = 1;
  doc["parameters"]["control"]["charge_ti_s"] = 99.0;
  doc["components"][3]["params"]["thermal_mass_J_per_K"] = 1.0e6;
  ProjectMigration m;
  const Project p = projectFromJson(doc, "both.json", &m);
  EXPECT_DOUBLE_EQ(p.parameters.control.battery_ti_s, defaultProject().parameters.control.battery_ti_s);
  EXPECT_EQ(p.components[3].param("pack_mass_kg"), defaultProject().components[3].param("pack_mass_kg"));
  ASSERT_EQ(m.warnings.size(), 2u);
  EXPECT_NE(m.warnings[0].message.find("dropped"), std::string::npos) << m.warnings[0].message;
  EXPECT_NE(m.warnings[1].message.find("dropped"), std::string::npos) << m.warnings[1].message;
}

}  // namespace
}  // namespace tmsarch
