// enumerate under a time limit and Ctrl-C (docs/method.md#faults): the
// limit bounds the whole command, and a cancelled run writes nothing.
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <thread>

#include <nlohmann/json.hpp>

#include "tests/faults/ChildProcess.h"

namespace tmsarch::faults {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

TEST(EnumerateFaults, TheTimeLimitBoundsTheWholeCommand) {
  ScratchFolder scratch;
  // Branching on every tie finds thousands of architectures on the default
  // project: far more than two seconds of search, placement and writing.
  Finished r = runCli({"enumerate", "--policy", "all", "--time-limit", "2", "--out", scratch / "e"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_LT(r.seconds, 3.5) << "the whole command, not only the search";
  EXPECT_NE(r.out.find("stopped by the time limit of 2 s"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("place valves and write: "), std::string::npos) << "progress while writing:\n" << r.err;
  const auto summary = nlohmann::json::parse(readText(scratch / "e/summary.json"));
  EXPECT_TRUE(summary["time_limit_reached"].get<bool>());
  EXPECT_FALSE(summary["completed"].get<bool>());
  EXPECT_LE(summary["command_elapsed_s"].get<double>(), 2.2);
  EXPECT_GT(summary["unique"].get<int>(), 0) << "a quarter of the budget is left for placing and writing";
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(scratch / "e/architectures")) files += e.is_regular_file();
  EXPECT_EQ(files, summary["unique"].get<std::size_t>());
  // The real wall time is what the summary line states.
  const auto at = r.out.find(" in ");
  ASSERT_NE(at, std::string::npos);
  EXPECT_NEAR(std::stod(r.out.substr(at + 4)), summary["command_elapsed_s"].get<double>(), 0.05);
}

TEST(EnumerateFaults, CtrlCDuringTheSearchWritesNothing) {
  ScratchFolder scratch;
  ChildProcess child({"enumerate", "--policy", "all", "--time-limit", "30", "--out", scratch / "e"});
  std::this_thread::sleep_for(500ms);
  ASSERT_TRUE(child.running()) << child.err();
  child.signal(SIGINT);
  const auto signalled = std::chrono::steady_clock::now();
  EXPECT_EQ(child.wait(10s), 130) << child.err();
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - signalled).count(), 2.0)
      << "cancelling is prompt";
  EXPECT_NE(child.err().find("cancelled; nothing was written"), std::string::npos) << child.err();
  EXPECT_FALSE(fs::exists(scratch / "e"));
  std::size_t entries = 0;
  for (const auto& e : fs::directory_iterator(scratch.path())) entries += (void(e), 1);
  EXPECT_EQ(entries, 0u) << "no staging folder or lock left";
}

}  // namespace
}  // namespace tmsarch::faults
