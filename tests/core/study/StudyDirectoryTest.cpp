#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <sstream>

#include "core/model/AtomicFile.h"
#include "core/model/Diagnostic.h"
#include "core/study/DirectoryLock.h"
#include "core/study/StudyDirectory.h"

namespace tmsarch {
namespace {

namespace fs = std::filesystem;

class StudyDirectoryTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "tmsarch-studydir-XXXXXX").string();
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    root_ = pattern;
    target_ = (fs::path(root_) / "study").string();
  }
  void TearDown() override { fs::remove_all(root_); }

  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(root_)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }
  static std::string read(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  static std::string messageOf(const std::function<void()>& f) {
    try {
      f();
    } catch (const InputError& e) {
      return e.diagnostics().at(0).message;
    }
    return "(no error)";
  }

  std::string root_, target_;
};

TEST_F(StudyDirectoryTest, TheFolderAppearsOnlyOnCommitWithTheMarkerLast) {
  StudyDirectory dir(target_);
  writeFileAtomically(dir.staging() + "/run.json", "{\"threads\": 2}\n");
  writeFileAtomically(dir.staging() + "/results.json", "{}\n");
  EXPECT_FALSE(fs::exists(target_));
  EXPECT_EQ(entries(), (std::vector<std::string>{".study.lock", fs::path(dir.staging()).filename().string()}));
  EXPECT_FALSE(StudyDirectory::isComplete(dir.staging()));
  dir.commit();
  EXPECT_TRUE(StudyDirectory::isComplete(target_));
  EXPECT_EQ(read(target_ + "/run.json"), "{\n  \"complete\": true,\n  \"threads\": 2\n}\n");
  EXPECT_EQ(read(target_ + "/results.json"), "{}\n");
  EXPECT_EQ(entries(), (std::vector<std::string>{".study.lock", "study"}));
}

// A flush that fails while committing (here injected: EIO from fsync) is
// reported with errno, and the earlier study stays in place untouched.
TEST_F(StudyDirectoryTest, AFailedFlushBeforeTheRenameKeepsTheEarlierStudy) {
  {
    StudyDirectory first(target_);
    writeFileAtomically(first.staging() + "/results.json", "old\n");
    first.commit();
  }
  StudyDirectory second(target_);
  writeFileAtomically(second.staging() + "/results.json", "new\n");
  failSyncsForTest(EIO);
  const std::string message = messageOf([&] { second.commit(); });
  failSyncsForTest(0);
  EXPECT_EQ(message, "flushing the file to the disk failed: Input/output error (EIO)");
  EXPECT_EQ(read(target_ + "/results.json"), "old\n");
  EXPECT_TRUE(StudyDirectory::isComplete(target_));
}

TEST_F(StudyDirectoryTest, ARerunReplacesTheEarlierFolderWholeAndOnlyOnCommit) {
  {
    StudyDirectory first(target_);
    writeFileAtomically(first.staging() + "/stale.csv", "old\n");
    first.commit();
  }
  {
    StudyDirectory discarded(target_);
    writeFileAtomically(discarded.staging() + "/new.csv", "new\n");
    // Destroyed without commit: the earlier study stays as it was.
  }
  EXPECT_TRUE(fs::exists(target_ + "/stale.csv"));
  EXPECT_FALSE(fs::exists(target_ + "/new.csv"));
  {
    StudyDirectory second(target_);
    writeFileAtomically(second.staging() + "/new.csv", "new\n");
    second.commit();
  }
  EXPECT_FALSE(fs::exists(target_ + "/stale.csv")) << "stale files of the earlier run are gone";
  EXPECT_EQ(read(target_ + "/new.csv"), "new\n");
  EXPECT_EQ(entries(), (std::vector<std::string>{"study"})) << "no staging, old folder or lock left";
}

TEST_F(StudyDirectoryTest, ASecondHolderIsRefusedNamingTheFirst) {
  StudyDirectory first(target_);
  const std::string message = messageOf([&] { StudyDirectory second(target_); });
  EXPECT_EQ(message.rfind("another run is writing this folder (pid " + std::to_string(::getpid()) + " on ", 0), 0u)
      << message;
  EXPECT_NE(message.find(", started 20"), std::string::npos) << message;
}

TEST_F(StudyDirectoryTest, TheLockIsReleasedWithItsHolder) {
  { DirectoryLock lock(target_); }
  EXPECT_FALSE(fs::exists(fs::path(root_) / ".study.lock"));
  DirectoryLock again(target_);
  EXPECT_TRUE(fs::exists(again.lockPath()));
}

TEST_F(StudyDirectoryTest, WhatDeadRunsLeftIsRemovedByTheNextRun) {
  fs::create_directories(fs::path(root_) / ".study.tmp-AbC123" / "timeseries");
  fs::create_directories(fs::path(root_) / ".study.old-XyZ789");
  fs::create_directories(fs::path(root_) / ".other.tmp-keep");
  std::ofstream(fs::path(root_) / ".study.lock") << "pid 1 on gone, started long ago\n";  // a stale lock file
  StudyDirectory dir(target_);
  dir.commit();
  EXPECT_EQ(entries(), (std::vector<std::string>{".other.tmp-keep", ".study.lock", "study"}));
}

TEST_F(StudyDirectoryTest, FilesAndForeignFoldersAreNeverReplaced) {
  std::ofstream(target_) << "x";
  EXPECT_EQ(messageOf([&] { StudyDirectory d(target_); }), "is a file, not a folder");
  fs::remove(target_);
  fs::create_directory(target_);
  std::ofstream(target_ + "/notes.txt") << "mine";
  EXPECT_EQ(messageOf([&] { StudyDirectory d(target_); }),
            "is a folder with other files, not an earlier study's output (it would be replaced whole)");
  EXPECT_TRUE(fs::exists(target_ + "/notes.txt"));
  EXPECT_EQ(messageOf([] { StudyDirectory d("/"); }), "cannot be an output folder (it is the root)");
}

TEST_F(StudyDirectoryTest, TrailingSeparatorsNameTheSameFolder) {
  StudyDirectory dir(target_ + "/");
  EXPECT_EQ(dir.target(), target_);
  EXPECT_EQ(messageOf([&] { StudyDirectory d(root_ + "/./study"); }).rfind("another run is writing", 0), 0u);
}

TEST(AtomicFile, FailedWritesCarryTheSystemsReason) {
  try {
    writeFileAtomically("/nonexistent-folder/x.json", "{}");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostics().at(0).file, "/nonexistent-folder/x.json");
    EXPECT_EQ(e.diagnostics().at(0).message, "cannot write the file: No such file or directory (ENOENT)");
  }
  EXPECT_EQ(systemReason(ENOSPC), "No space left on device (ENOSPC)");
}

}  // namespace
}  // namespace tmsarch
