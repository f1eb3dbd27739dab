#include <gtest/gtest.h>

#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/model/AtomicFile.h"
#include "core/model/Diagnostic.h"

namespace tmsarch {
namespace {

namespace fs = std::filesystem;

class AtomicFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "tmsarch-atomic-XXXXXX").string();
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    root_ = pattern;
  }
  void TearDown() override {
    failSyncsForTest(0);
    fs::remove_all(root_);
  }
  static std::string read(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  std::string root_;
};

TEST_F(AtomicFileTest, WritesAndReplacesWithSyncsThatSucceed) {
  const std::string path = root_ + "/a.json";
  writeFileAtomically(path, "one\n");
  writeFileAtomically(path, "two\n");
  EXPECT_EQ(read(path), "two\n");
  EXPECT_FALSE(fs::exists(path + ".tmp-save"));
  EXPECT_NO_THROW(syncFolder(root_));
  EXPECT_NO_THROW(syncFile(path));
}

// A failed fsync (a disk error, a full disk on a file system that allocates
// late) fails the write with errno, before the rename: the old file stays
// and no temporary file is left.
TEST_F(AtomicFileTest, AFailedFlushFailsTheWriteWithErrnoAndKeepsTheOldFile) {
  const std::string path = root_ + "/a.json";
  writeFileAtomically(path, "old\n");
  failSyncsForTest(EIO);
  try {
    writeFileAtomically(path, "new\n");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    EXPECT_EQ(e.diagnostics()[0].file, path);
    EXPECT_EQ(e.diagnostics()[0].message, "flushing the file to the disk failed: Input/output error (EIO)");
    EXPECT_EQ(e.diagnostics()[0].fix, "the disk reported an error: check it, or choose a folder on another disk");
  }
  failSyncsForTest(0);
  EXPECT_EQ(read(path), "old\n");
  EXPECT_FALSE(fs::exists(path + ".tmp-save"));
}

// A deferred write replaces the file as atomically as the synced one (no
// temporary file left, the new contents whole) and makes no flush of its
// own: with every flush failing it still succeeds, and the failure shows at
// the file system's flush, which names the folder and errno.
TEST_F(AtomicFileTest, ADeferredWriteReplacesTheFileAndTheFileSystemFlushReportsAFailure) {
  const std::string path = root_ + "/series.csv";
  writeFileDeferringSync(path, "one\n");
  failSyncsForTest(EIO);
  EXPECT_NO_THROW(writeFileDeferringSync(path, "two\n"));
  EXPECT_EQ(read(path), "two\n");
  EXPECT_FALSE(fs::exists(path + ".tmp-save"));
  try {
    syncFileSystem(root_);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    EXPECT_EQ(e.diagnostics()[0].file, root_);
    EXPECT_EQ(e.diagnostics()[0].message, "flushing the folder's files to the disk failed: Input/output error (EIO)");
  }
  failSyncsForTest(0);
  EXPECT_NO_THROW(syncFileSystem(root_));
  try {
    syncFileSystem(root_ + "/missing");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostics()[0].file, root_ + "/missing");
    EXPECT_NE(e.diagnostics()[0].message.find("No such file or directory (ENOENT)"), std::string::npos);
  }
}

TEST_F(AtomicFileTest, AFailedFolderFlushNamesTheFolderAndErrno) {
  failSyncsForTest(ENOSPC);
  try {
    syncFolder(root_);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostics()[0].file, root_);
    EXPECT_EQ(e.diagnostics()[0].message, "flushing the folder to the disk failed: No space left on device (ENOSPC)");
    EXPECT_EQ(e.diagnostics()[0].fix, "free space on the disk, or choose another folder");
  }
}

}  // namespace
}  // namespace tmsarch
