#include <gtest/gtest.h>

#include <filesystem>

#include "core/model/Diagnostic.h"
#include "core/sim/DriveCycle.h"

namespace tmsarch {
namespace {

std::string firstWhere(const InputError& e) {
  return e.diagnostics().empty() ? "" : e.diagnostics()[0].where;
}

TEST(DriveCycle, CsvInMphAndKmhWithInterpolationAndRepeat) {
  auto c = parseDriveCycle("time_s,speed_kmh\n0,0\n10,36\n20,36\n", "a.csv");
  ASSERT_EQ(c.time_s.size(), 3u);
  EXPECT_DOUBLE_EQ(c.speedAt(5), 5.0);  // 18 km/h
  EXPECT_DOUBLE_EQ(c.accelerationAt(5), 1.0);
  EXPECT_DOUBLE_EQ(c.accelerationAt(15), 0.0);
  EXPECT_DOUBLE_EQ(c.speedAt(25), 5.0);  // repeats after 20 s
  auto m = parseDriveCycle("time_s, speed_mph\r\n0,0\r\n1,10\r\n", "b.csv");
  EXPECT_NEAR(m.speed_mps[1], 4.4704, 1e-12);
  const auto s = cycleStats(c);
  EXPECT_DOUBLE_EQ(s.duration_s, 20);
  EXPECT_NEAR(s.distance_km, 0.15, 1e-12);  // 50 m ramp + 100 m cruise
  EXPECT_NEAR(s.meanSpeed_kmh, 27, 1e-9);
  EXPECT_NEAR(s.maxSpeed_kmh, 36, 1e-9);
  EXPECT_NEAR(s.maxAcceleration_mps2, 1.0, 1e-12);
  EXPECT_EQ(s.stops, 0);
}

TEST(DriveCycle, EpaScheduleFormatParses) {
  const std::string text =
      "EPA US06 Driving Schedule\n"
      "test time, secs\tmph\n"
      "0\t0\n1\t0\n2\t5.5\n3\t11\n4\t0\n5\t0\n6\t3\n7\t0\n";
  auto c = parseDriveCycle(text, "us06.txt");
  ASSERT_EQ(c.time_s.size(), 8u);
  EXPECT_NEAR(c.speed_mps[3], 11 * 0.44704, 1e-12);
  // One stop inside (at 4 s); the final one at 7 s does not count.
  EXPECT_EQ(cycleStats(c).stops, 1);
}

TEST(DriveCycle, MalformedInputNamesTheLine) {
  struct Case {
    const char* text;
    const char* where;
    const char* words;
  };
  const Case cases[] = {
      {"time_s,speed_mph\n0,0\n1,x\n", "line 3", "not a number"},
      {"time_s,speed_mph\n0,0\n2,1\n2,3\n", "line 4", "does not increase"},
      {"time_s,speed_mph\n0,0\n1,3\n0.5,3\n", "line 4", "does not increase"},
      {"time_s,speed_mph\n0,0\n1,-3\n", "line 3", "negative speed"},
      {"time_s,speed_mph\n0,0\n1,3,4\n", "line 3", "expected 2 fields"},
      {"time,speed\n0,0\n", "line 1", "unknown CSV header"},
      {"time_s,speed_mph\n0,0\n", "line 2", "fewer than two"},
      {"", "line 1", "empty"},
      {"EPA\nsecs\tmph\n0\t0\n1\tnan\n", "line 4", "not a number"},
      {"time_s,speed_kmh\n0,0\n1,1e400\n", "line 3", "speed '1e400' is out of range"},
      {"time_s,speed_kmh\n0,0\n1e400,1\n", "line 3", "time '1e400' is out of range"},
      {"time_s,speed_kmh\n0,0\n100,251\n", "line 3", "speed 251 km/h is above the 250 km/h limit of a road vehicle"},
      {"time_s,speed_mph\n0,0\n100,156\n", "line 3", "speed 156 mph is above the 250 km/h limit"},
      {"time_s,speed_kmh\n0,0\n10,40\n11,0\n", "line 4", "acceleration -11.11 m/s^2"},
      {"time_s,speed_kmh\n0,0\n2000000,0\n", "line 3", "time 2000000 s is beyond the 1000000 s limit"},
      {"\x7f\x01,\x80\n0,0\n", "line 1", "unknown CSV header '\\x7F\\x01,\\x80'"},
      {"\x89PNG\nIHDR garbage\n", "line 1", "not a drive cycle: neither a `time_s,speed_mph` CSV nor an EPA"},
  };
  for (const Case& c : cases) {
    try {
      parseDriveCycle(c.text, "bad.csv");
      ADD_FAILURE() << "accepted: " << c.text;
    } catch (const InputError& e) {
      EXPECT_EQ(firstWhere(e), c.where) << c.text;
      EXPECT_EQ(e.diagnostics()[0].file, "bad.csv");
      EXPECT_NE(e.diagnostics()[0].message.find(c.words), std::string::npos) << e.what();
      EXPECT_FALSE(e.diagnostics()[0].fix.empty());
    }
  }
  EXPECT_THROW(loadDriveCycle("/nonexistent/cycle.csv"), InputError);
}

TEST(DriveCycle, SharedUs06LoadsWithItsPublishedStatistics) {
  const std::string path = std::string(TMSARCH_SHARED_DATA_DIR) + "/us06.csv";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "no " << path << "; the EPA US06 file is optional test data";
  const auto s = cycleStats(loadDriveCycle(path));
  EXPECT_NEAR(s.distance_km, 12.89, 12.89 * 0.005);
  EXPECT_NEAR(s.maxSpeed_kmh, 129.2, 0.05);
  EXPECT_EQ(s.stops, 4);
  EXPECT_NEAR(s.maxAcceleration_mps2, 3.76, 0.03);
}

TEST(DriveCycle, DefaultStandInMatchesUs06PublishedStatistics) {
  const DriveCycle& c = defaultDriveCycle();
  EXPECT_TRUE(c.standIn);
  const auto s = cycleStats(c);
  EXPECT_DOUBLE_EQ(s.duration_s, 596);
  EXPECT_NEAR(s.distance_km, 12.8, 0.15);
  EXPECT_NEAR(s.meanSpeed_kmh, 77.9, 0.5);
  EXPECT_NEAR(s.maxSpeed_kmh, 129.2, 1e-9);
  EXPECT_NEAR(s.maxAcceleration_mps2, 3.78, 1e-9);
  EXPECT_EQ(s.stops, 4);
  EXPECT_DOUBLE_EQ(c.speed_mps.front(), 0.0);
  EXPECT_DOUBLE_EQ(c.speed_mps.back(), 0.0);
}

}  // namespace
}  // namespace tmsarch
