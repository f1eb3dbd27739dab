#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/model/Diagnostic.h"
#include "core/study/StudyJournal.h"

namespace tmsarch {
namespace {

namespace fs = std::filesystem;

ScenarioResult run(const std::string& name, double energy) {
  ScenarioResult s;
  s.scenario = name;
  s.ok = true;
  s.energy_kWh = energy;
  return s;
}

std::string scratchFile(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "tmsarch-journal-test";
  fs::create_directories(dir);
  fs::remove(dir / name);
  return (dir / name).string();
}

TEST(StudyJournal, MissingFileIsAnEmptyJournal) {
  const StudyJournal::Contents c = StudyJournal::read(scratchFile("missing.bin"));
  EXPECT_TRUE(c.records.empty());
  EXPECT_EQ(c.validBytes, 0u);
}

TEST(StudyJournal, RecordsComeBackInOrderAndATornTailIsIgnoredAndCutOff) {
  const std::string file = scratchFile("torn.bin");
  {
    StudyJournal j(file, 0);
    j.append("arch-002", {run("a", 1.5)});
    j.append("arch-001", {run("a", 2.5), run("b", 3.5)});
  }
  const auto whole = fs::file_size(file);
  {
    // A kill in the middle of a third record: its head and part of its body.
    std::ofstream torn(file, std::ios::app | std::ios::binary);
    torn << "TMJ1" << std::string("\x30\x00\x00\x00\x00\x00\x00\x00", 8) << "part";
  }
  StudyJournal::Contents c = StudyJournal::read(file);
  ASSERT_EQ(c.records.size(), 2u);
  EXPECT_EQ(c.validBytes, whole);
  EXPECT_EQ(c.records[0].archId, "arch-002");
  EXPECT_EQ(c.records[0].runs[0].energy_kWh, 1.5);
  EXPECT_EQ(c.records[1].archId, "arch-001");
  ASSERT_EQ(c.records[1].runs.size(), 2u);
  EXPECT_EQ(c.records[1].runs[1].scenario, "b");
  // Appending after the intact records cuts the torn one off first.
  {
    StudyJournal j(file, c.validBytes);
    j.append("arch-003", {run("a", 4.5)});
  }
  c = StudyJournal::read(file);
  ASSERT_EQ(c.records.size(), 3u);
  EXPECT_EQ(c.records[2].archId, "arch-003");
  EXPECT_EQ(c.validBytes, fs::file_size(file));
}

TEST(StudyJournal, ACorruptedRecordEndsTheJournal) {
  const std::string file = scratchFile("corrupt.bin");
  {
    StudyJournal j(file, 0);
    j.append("arch-001", {run("a", 1.0)});
    j.append("arch-002", {run("a", 2.0)});
  }
  const auto size = fs::file_size(file);
  {
    std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(size - 12));  // inside the second record's payload
    f.put('\x7f');
  }
  const StudyJournal::Contents c = StudyJournal::read(file);
  ASSERT_EQ(c.records.size(), 1u);
  EXPECT_EQ(c.records[0].archId, "arch-001");
}

TEST(StudyJournal, UnwritableFolderNamesTheFile) {
  try {
    StudyJournal j("/nonexistent-folder/journal.bin", 0);
    FAIL() << "opened a journal in a missing folder";
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostics().at(0).file, "/nonexistent-folder/journal.bin");
    EXPECT_NE(e.diagnostics().at(0).message.find("cannot open the study journal"), std::string::npos);
  }
}

}  // namespace
}  // namespace tmsarch
