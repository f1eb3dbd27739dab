// An output folder that cannot take the study (docs/method.md#faults): a
// file, a read-only folder, a full disk. Each is found before computing and
// reported with the system's reason, exit 2; a disk that fills during the
// write phase is reported the same way and never ends in exit 0.
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "tests/faults/ChildProcess.h"

namespace tmsarch::faults {
namespace {

namespace fs = std::filesystem;

constexpr int kNobody = 65534;

std::vector<std::string> studyArgs(const std::string& project, const std::string& out,
                                   const std::string& series = "summary") {
  return {"study",        "--project", project,     "--sequences", "3",     "--no-pdf",
          "--timeseries", series,      "--threads", "2",           "--out", out};
}

void expectRefusedBeforeComputing(const Finished& r) {
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(r.err.find("[enumerate]"), std::string::npos) << "the folder is checked before computing:\n" << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST(OutputFolderFaults, AFileInPlaceOfTheFolder) {
  ScratchFolder scratch;
  std::ofstream(scratch / "taken") << "x\n";
  Finished r = runCli(studyArgs(smallProject(), scratch / "taken"));
  expectRefusedBeforeComputing(r);
  EXPECT_NE(r.err.find("taken: is a file, not a folder"), std::string::npos) << r.err;
  EXPECT_EQ(readText(scratch / "taken"), "x\n");
}

// The suite runs as root, who may write anywhere: the child drops to
// "nobody" as a user would be.
TEST(OutputFolderFaults, AReadOnlyFolderAsAnUnprivilegedUser) {
  if (::geteuid() != 0) GTEST_SKIP() << "needs root to start a child as nobody";
  ScratchFolder scratch;
  const std::string project = scratch / "project.json";
  fs::copy_file(smallProject(), project);
  ::chmod(project.c_str(), 0644);
  const std::string ro = scratch / "read-only";
  fs::create_directory(ro);
  ::chmod(ro.c_str(), 0555);
  Finished r = runCli(studyArgs(project, ro + "/study"), kNobody);
  if (r.code == 126) GTEST_SKIP() << "cannot switch to user nobody here";
  expectRefusedBeforeComputing(r);
  EXPECT_NE(r.err.find("Permission denied (EACCES)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(ro + "/study"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(ro + "/study"));

  // An earlier study's folder the user cannot replace.
  const std::string mine = scratch / "locked-study";
  Finished made = runCli(studyArgs(project, mine));
  ASSERT_TRUE(made.code == 0 || made.code == 1) << made.err;
  ::chmod(scratch.path().c_str(), 0777);
  ::chmod(mine.c_str(), 0555);
  Finished again = runCli(studyArgs(project, mine), kNobody);
  expectRefusedBeforeComputing(again);
  EXPECT_NE(again.err.find("Permission denied (EACCES)"), std::string::npos) << again.err;
  ::chmod(scratch.path().c_str(), 0755);
}

// A small tmpfs: full from the start, or too small for the results.
class FullDisk : public ::testing::Test {
 protected:
  void mountTmpfs(const char* size) {
    mountPoint_ = scratch_ / "disk";
    fs::create_directory(mountPoint_);
    const std::string options = std::string("size=") + size + ",mode=0755";
    if (::mount("tmpfs", mountPoint_.c_str(), "tmpfs", 0, options.c_str()) != 0)
      GTEST_SKIP() << "cannot mount a tmpfs here (" << std::strerror(errno) << ")";
    mounted_ = true;
  }
  void fill() {
    std::ofstream f(mountPoint_ + "/filler", std::ios::binary);
    const std::string block(4096, 'x');
    while (f.write(block.data(), block.size())) {
    }
  }
  void TearDown() override {
    if (mounted_) ::umount2(mountPoint_.c_str(), MNT_DETACH);
  }
  ScratchFolder scratch_;
  std::string mountPoint_;
  bool mounted_ = false;
};

TEST_F(FullDisk, AFullDiskIsFoundBeforeComputing) {
  mountTmpfs("512k");
  if (!mounted_) return;
  fill();
  Finished r = runCli(studyArgs(smallProject(), mountPoint_ + "/study"));
  expectRefusedBeforeComputing(r);
  EXPECT_NE(r.err.find("No space left on device (ENOSPC)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("fix: free space on the disk"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(mountPoint_ + "/study"));
}

TEST_F(FullDisk, ADiskThatFillsDuringTheWritePhaseFailsWithTheReasonAndLeavesNothing) {
  mountTmpfs("768k");
  if (!mounted_) return;
  Finished r = runCli(studyArgs(smallProject(), mountPoint_ + "/study", "full"));
  EXPECT_EQ(r.code, 2) << r.err;
  // The time series are written as they are simulated: the disk fills
  // while the run writes its outputs, after the probe at the start.
  EXPECT_NE(r.err.find("[simulate]"), std::string::npos) << "the disk should fill while writing:\n" << r.err;
  EXPECT_NE(r.err.find("/study/timeseries/"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("No space left on device (ENOSPC)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("was not written"), std::string::npos) << r.err;
  // The message names the folder the user gave, not the staging folder.
  EXPECT_EQ(r.err.find(".study.tmp-"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(mountPoint_ + "/study"));
  std::size_t entries = 0;
  for (const auto& e : fs::directory_iterator(mountPoint_)) entries += (void(e), 1);
  EXPECT_EQ(entries, 0u) << "the staging folder and the lock are removed";
  EXPECT_TRUE(r.out.empty()) << r.out;
}

}  // namespace
}  // namespace tmsarch::faults
