#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "core/model/Diagnostic.h"
#include "core/sim/Sha256.h"
#include "core/sim/StandardCycles.h"

namespace tmsarch {
namespace {

constexpr double kMile_km = 1.609344;
constexpr double kMph_kmh = 1.609344;

// FIPS 180-2, appendix B: one block, two blocks (the padding spills over),
// and a million bytes; plus the empty message.
TEST(Sha256, MatchesTheFipsTestVectors) {
  EXPECT_EQ(sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256Hex(std::string(1000000, 'a')), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

struct Published {
  const char* name;
  double duration_s;
  double distance_km;
  double distanceTolerance_km;
  double maxSpeed_kmh;
};

// The published figures (resources/cycles/README.md). The distance is the
// trapezoidal integral of the 1 Hz table, the interpolation the simulator
// uses; the published distance is that integral rounded, so the tolerance is
// half a unit of its last digit: 0.005 mi for the EPA schedules (published
// in miles), 0.005 km for the WLTC (23.27 km).
const Published kPublished[] = {
    {"UDDS", 1369, 7.45 * kMile_km, 0.005 * kMile_km, 56.7 * kMph_kmh},
    {"HWFET", 765, 10.26 * kMile_km, 0.005 * kMile_km, 59.9 * kMph_kmh},
    {"US06", 600, 8.01 * kMile_km, 0.005 * kMile_km, 80.3 * kMph_kmh},
    {"WLTC3b", 1800, 23.27, 0.005, 131.3},
};

void expectPublished(const Published& p) {
  const DriveCycle& c = standardDriveCycle(p.name);
  EXPECT_EQ(c.name, p.name);
  EXPECT_FALSE(c.standIn);
  const DriveCycleStats s = cycleStats(c);
  EXPECT_DOUBLE_EQ(s.duration_s, p.duration_s);
  EXPECT_EQ(c.time_s.size(), static_cast<std::size_t>(p.duration_s) + 1) << "one sample a second from 0";
  EXPECT_NEAR(s.distance_km, p.distance_km, p.distanceTolerance_km);
  // The maximum is a sample as written: exact up to the unit conversion.
  EXPECT_NEAR(s.maxSpeed_kmh, p.maxSpeed_kmh, 1e-9);
  EXPECT_DOUBLE_EQ(c.speed_mps.front(), 0.0);
  EXPECT_DOUBLE_EQ(c.speed_mps.back(), 0.0);
}

TEST(StandardCycles, UddsHasItsPublishedDurationDistanceAndMaxSpeed) {
  expectPublished(kPublished[0]);
}
TEST(StandardCycles, HwfetHasItsPublishedDurationDistanceAndMaxSpeed) {
  expectPublished(kPublished[1]);
}
TEST(StandardCycles, WltcClass3bHasItsPublishedDurationDistanceAndMaxSpeed) {
  expectPublished(kPublished[3]);
  // The GTR's own check of the table: the speeds sum to 83758.6 km/h.
  double sum_kmh = 0;
  for (double v : standardDriveCycle("WLTC3b").speed_mps) sum_kmh += v * 3.6;
  EXPECT_NEAR(sum_kmh, 83758.6, 1e-6);
}

TEST(StandardCycles, Us06IsThe596SecondScheduleThenIdle) {
  expectPublished(kPublished[2]);
  // EPA's file runs to 600 s: the 596 s schedule ends at rest from 594 s.
  const DriveCycle& c = standardDriveCycle("US06");
  for (std::size_t i = 594; i < c.time_s.size(); ++i) EXPECT_DOUBLE_EQ(c.speed_mps[i], 0.0) << c.time_s[i];
  EXPECT_GT(c.speed_mps[593], 0.0);
  EXPECT_EQ(cycleStats(c).stops, 4);
}

TEST(StandardCycles, Us06IsTheSameAsTheIndependentCopyOfTheEpaFile) {
  const std::string path = std::string(TMSARCH_SHARED_DATA_DIR) + "/us06.csv";
  if (!std::filesystem::exists(path))
    GTEST_SKIP() << "no " << path << ": the independent US06 copy is optional test data";
  const DriveCycle other = loadDriveCycle(path);
  const DriveCycle& shipped = standardDriveCycle("US06");
  ASSERT_EQ(other.time_s.size(), shipped.time_s.size());
  for (std::size_t i = 0; i < other.time_s.size(); ++i) {
    EXPECT_EQ(other.time_s[i], shipped.time_s[i]);
    EXPECT_EQ(other.speed_mps[i], shipped.speed_mps[i]) << "t = " << other.time_s[i];
  }
}

TEST(StandardCycles, NamesMatchWithoutRegardToCase) {
  EXPECT_EQ(findStandardCycle("us06"), findStandardCycle("US06"));
  ASSERT_NE(findStandardCycle("wltc3B"), nullptr);
  EXPECT_STREQ(findStandardCycle("wltc3B")->name, "WLTC3b");
  EXPECT_STREQ(findStandardCycle("Hwfet")->name, "HWFET");
  EXPECT_EQ(findStandardCycle("default"), nullptr) << "the stand-in is no official schedule";
  EXPECT_EQ(findStandardCycle("US06.csv"), nullptr);
  EXPECT_EQ(&standardDriveCycle("udds"), &standardDriveCycle("UDDS")) << "parsed once";
}

TEST(StandardCycles, LoadCycleSourceTellsNamesStandInAndFilesApart) {
  EXPECT_TRUE(loadCycleSource("default").standIn);
  EXPECT_EQ(loadCycleSource("hwfet").name, "HWFET");
  EXPECT_EQ(loadCycleSource("hwfet").time_s.size(), 766u);
  const auto dir = std::filesystem::temp_directory_path() / "tmsarch-standard-cycles";
  std::filesystem::create_directories(dir);
  const std::string file = (dir / "two.csv").string();
  std::ofstream(file) << "time_s,speed_kmh\n0,0\n10,36\n";
  EXPECT_DOUBLE_EQ(loadCycleSource(file).speedAt(5), 5.0);  // 0 to 10 m/s over 10 s
  EXPECT_THROW(loadCycleSource((dir / "missing.csv").string()), InputError);
}

TEST(StandardCycles, AnUnknownNameListsTheKnownOnesWithTheClosest) {
  try {
    standardDriveCycle("US6");
    FAIL() << "US6 is no schedule";
  } catch (const InputError& e) {
    const Diagnostic& d = e.diagnostics().at(0);
    EXPECT_EQ(d.message, "no built-in drive cycle has this name");
    EXPECT_EQ(d.fix.rfind("did you mean \"US06\"? use a built-in cycle (default, UDDS, HWFET, US06, WLTC3b", 0), 0u)
        << d.fix;
  }
}

TEST(StandardCycles, CorruptEmbeddedDataIsAClearError) {
  const StandardCycle& udds = *findStandardCycle("UDDS");
  std::string bytes(udds.bytes());
  ASSERT_EQ(sha256Hex(bytes), udds.sha256);
  bytes[bytes.find("56.7")] = '6';  // one digit of the peak speed
  try {
    parseStandardCycle(udds, bytes);
    FAIL() << "a changed byte must not load";
  } catch (const InputError& e) {
    const Diagnostic& d = e.diagnostics().at(0);
    EXPECT_EQ(d.file, "built-in cycle UDDS (resources/cycles/UDDS.csv)");
    EXPECT_NE(d.message.find("corrupt"), std::string::npos) << d.message;
    EXPECT_NE(d.message.find(sha256Hex(bytes)), std::string::npos);
    EXPECT_NE(d.message.find(udds.sha256), std::string::npos);
    EXPECT_NE(d.fix.find("rebuild"), std::string::npos);
  }
}

// The README's checksum table is what the program checks, and each digest
// is that of the file in resources/cycles.
TEST(StandardCycles, ReadmeDigestsAreTheProgramsAndTheFiles) {
  const std::filesystem::path dir = std::filesystem::path(TMSARCH_TEST_DATA_DIR) / ".." / ".." / "resources" / "cycles";
  std::ifstream readme(dir / "README.md");
  ASSERT_TRUE(readme) << dir;
  std::stringstream text;
  text << readme.rdbuf();
  const std::string body = text.str();
  for (const StandardCycle& c : standardCycles()) {
    const std::string file = std::string(c.name) + ".csv";
    const std::regex row("\\| `" + file + "` \\| `([0-9a-f]{64})` \\|");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(body, m, row)) << file << " has no checksum row";
    EXPECT_EQ(m[1].str(), c.sha256) << file;
    std::ifstream in(dir / file, std::ios::binary);
    std::stringstream bytes;
    bytes << in.rdbuf();
    EXPECT_EQ(sha256Hex(bytes.str()), c.sha256) << file;
    EXPECT_EQ(bytes.str(), std::string(c.bytes())) << file << " is embedded as it is";
  }
}

}  // namespace
}  // namespace tmsarch
