// Loading for editing (docs/method.md#faults): a project saved with semantic problems opens
// again with its problems listed, while the strict load used by the CLI and
// the study still refuses it; a file whose structure is broken is refused by
// both.
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/model/ProjectFile.h"
#include "tests/core/model/ProjectTestSupport.h"

namespace tmsarch {
namespace {

namespace fs = std::filesystem;
using testing::hasProblem;

// The default project with mode 2's conditions made equal to mode 1's: the
// two modes then contradict each other (a semantic problem only).
Project overlappingModes() {
  Project p = defaultProject();
  p.modes[1].conditions = p.modes[0].conditions;
  return p;
}

class LenientLoad : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("tmsarch-lenient-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  std::string write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }
  fs::path dir_;
};

TEST_F(LenientLoad, OverlappingModesLoadForEditingButNotStrictly) {
  const Project saved = overlappingModes();
  const std::string path = (dir_ / "overlap.json").string();
  saveProject(saved, path);

  const LoadedProject loaded = loadProjectForEditing(path);
  EXPECT_TRUE(loaded.project == saved);
  ASSERT_EQ(loaded.problems.size(), 1u) << testing::describe(loaded.problems);
  EXPECT_TRUE(hasProblem(loaded.problems, "/modes/1/conditions", "modes 1 and 2 contradict each other"));
  EXPECT_EQ(loaded.problems.front().file, path);
  // The same problems as the in-memory validation the editors use.
  EXPECT_EQ(loaded.problems.size(), validateProject(saved, path).size());

  try {
    loadProject(path);
    ADD_FAILURE() << "the strict load accepted a project with contradicting modes";
  } catch (const InputError& e) {
    EXPECT_TRUE(hasProblem(e.diagnostics(), "/modes/1/conditions", "modes 1 and 2 contradict each other"));
  }
}

TEST(LenientParse, TextVariantMatchesTheFileVariant) {
  const Project saved = overlappingModes();
  const LoadedProject loaded = parseProjectForEditing(serializeProject(saved), "p.json");
  EXPECT_TRUE(loaded.project == saved);
  EXPECT_TRUE(hasProblem(loaded.problems, "/modes/1/conditions", "modes 1 and 2 contradict each other"));
  EXPECT_THROW(parseProject(serializeProject(saved), "p.json"), InputError);
}

TEST(LenientParse, ValidProjectHasNoProblems) {
  const LoadedProject loaded = parseProjectForEditing(defaultProjectText(), "<default project>");
  EXPECT_TRUE(loaded.problems.empty()) << testing::describe(loaded.problems);
  EXPECT_TRUE(loaded.project == defaultProject());
}

TEST_F(LenientLoad, SyntaxErrorThrowsInBoth) {
  const std::string path = write("broken.json", "{ \"format\": \"tmsarch-project\", ");
  EXPECT_THROW(loadProject(path), InputError);
  try {
    loadProjectForEditing(path);
    ADD_FAILURE() << "a syntax error loaded for editing";
  } catch (const InputError& e) {
    ASSERT_FALSE(e.diagnostics().empty());
    EXPECT_NE(e.diagnostics().front().where.find("line"), std::string::npos) << testing::describe(e.diagnostics());
  }
  EXPECT_THROW(loadProjectForEditing((dir_ / "missing.json").string()), InputError);
  EXPECT_THROW(parseProjectForEditing("  \n", "empty.json"), InputError);
}

TEST(LenientParse, StructuralProblemsStillThrow) {
  // An unknown component reference would leave an edge without components.
  auto doc = testing::defaultProjectDocument();
  doc["modes"][0]["edges"][0]["from"] = "NOPE";
  try {
    parseProjectForEditing(doc.dump(2), "p.json");
    ADD_FAILURE() << "an unknown component reference loaded for editing";
  } catch (const InputError& e) {
    EXPECT_TRUE(hasProblem(e.diagnostics(), "/modes/0/edges/0/from", "unknown component \"NOPE\""));
  }
  // An edge that is not an object would be kept as a {-1, -1} placeholder.
  doc = testing::defaultProjectDocument();
  doc["modes"][0]["edges"][0] = 3;
  EXPECT_THROW(parseProjectForEditing(doc.dump(2), "p.json"), InputError);
  // A wrong type.
  doc = testing::defaultProjectDocument();
  doc["study"]["sequences"] = "many";
  EXPECT_THROW(parseProjectForEditing(doc.dump(2), "p.json"), InputError);
  // Another kind of file.
  doc = testing::defaultProjectDocument();
  doc["format"] = "tmsarch-architecture";
  EXPECT_THROW(parseProjectForEditing(doc.dump(2), "p.json"), InputError);
}

}  // namespace
}  // namespace tmsarch
