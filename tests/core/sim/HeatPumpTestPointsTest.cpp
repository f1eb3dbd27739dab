#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/model/ComponentKinds.h"
#include "core/model/ProjectFile.h"
#include "core/sim/devices/HeatPump.h"
#include "core/sim/devices/HeatPumpCycle.h"
#include "core/sim/devices/R1234yf.h"

// The default heat pump at the ambient temperatures of the published
// automotive heat-pump tests (resources/calibration.md, "Heating at the
// published test points"; the table there is this test's output:
// build/tests/core/sim/test_sim --gtest_filter='HeatPumpTestPoints.*').

namespace tmsarch {
namespace {

constexpr double kKelvin = 273.15;

// The test bench: the chiller's coolant arrives at the ambient
// temperature (an air-source evaporator sees ambient air; here a radiator
// brings the source loop to ambient) and the LCC's at 35 degC (the return of
// a heater core that warms cabin air towards 20 degC); both exchangers at the
// default refrigerant UA with 15 L/min of the default coolant.
constexpr double kCondenserInlet_C = 35;
constexpr double kFlow_Lpm = 15;

struct Bench {
  CompressorParameters compressor;
  double conductance_W_per_K;
};

Bench defaultBench() {
  const Project& project = defaultProject();
  const CoolantParameters& coolant = project.parameters.coolant;
  const double c = coolant.density_kg_per_m3 * coolant.cp_J_per_kgK * kFlow_Lpm / 60000.0;
  double ua = 0;
  for (const ParameterSpec& s : kindParameters(ComponentKind::Condenser))
    if (s.name == "refrigerant_ua_W_per_K") ua = s.defaultValue;
  return {compressorParameters(project.parameters.heatPump), c * -std::expm1(-ua / c)};
}

HeatPumpPoint atAmbient(const Bench& b, double ambient_C, double demand) {
  return solveHeatPump(b.compressor, demand, ExchangerSide{b.conductance_W_per_K, kCondenserInlet_C},
                       ExchangerSide{b.conductance_W_per_K, ambient_C});
}

// The speed at which the heat pump delivers `heat_W` into the condenser
// coolant (the condenser heat rises with the speed); full speed if it cannot.
HeatPumpPoint atCapacity(const Bench& b, double ambient_C, double heat_W) {
  double lo = 0, hi = 1;
  if (atAmbient(b, ambient_C, 1).condenser_W <= heat_W) return atAmbient(b, ambient_C, 1);
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (atAmbient(b, ambient_C, mid).condenser_W < heat_W ? lo : hi) = mid;
  }
  return atAmbient(b, ambient_C, 0.5 * (lo + hi));
}

void print(const Bench& b, const char* bench, double ambient, const HeatPumpPoint& r) {
  const double ratio = r1234yf::saturationPressure_Pa(r.condensing_C) / r1234yf::saturationPressure_Pa(r.evaporating_C);
  std::printf("%-9s %6.0f  %5.3f %6.1f %6.1f  %5.2f  %5.3f  %8.2f  %8.2f  %5.2f\n", bench, ambient, r.speedShare,
              r.evaporating_C, r.condensing_C, ratio, isentropicEfficiency(b.compressor, ratio), r.condenser_W / 1000,
              r.power_W / 1000, r.heatingCop());
}

// Published heating COPs of passenger-car heat pumps (physics data §2,
// resources/calibration.md): > 1.7 at -20 degC at maximum capacity, 3.10 kW
// at COP 3.26 at -10, 3.6 kW at 3.2 at -5, 4.2 kW at 1.9 at -1 (secondary
// coolant loop). Those units are about half the size of the default one, so
// the comparison runs at the published heating capacity (at -20 degC the
// smallest, 3.1 kW; at +7 degC, where nothing is published, the largest,
// 4.2 kW) rather than at full speed. The COP must lie within the envelope:
// above the -20 degC bound there, and between the lowest and highest values
// published from -10 to -1 degC at -10 ... 0 degC; at +7 degC above its
// value at 0 degC. At every point, full speed included, it stays below 0.7
// of Carnot between the coolant inlets.
TEST(HeatPumpTestPoints, HeatingCopWithinThePublishedRanges) {
  const Bench b = defaultBench();
  ASSERT_GT(b.conductance_W_per_K, 0);
  std::printf("bench     ambient  speed  T_e    T_c    ratio  eta_is  heat_kW  power_kW  COP\n");
  struct Point {
    double ambient_C, heat_W;
  };
  double copAtZero = 0;
  for (const Point& p : {Point{-20, 3100}, Point{-10, 3100}, Point{-5, 3600}, Point{0, 4200}, Point{7, 4200}}) {
    const HeatPumpPoint r = atCapacity(b, p.ambient_C, p.heat_W);
    ASSERT_TRUE(r.running()) << p.ambient_C;
    EXPECT_NEAR(r.condenser_W, p.heat_W, 1) << p.ambient_C;
    print(b, "published", p.ambient_C, r);
    const double cop = r.heatingCop();
    if (p.ambient_C <= -20) {
      EXPECT_GT(cop, 1.7) << p.ambient_C;
    } else if (p.ambient_C <= 0) {
      EXPECT_GE(cop, 1.9) << p.ambient_C;
      EXPECT_LE(cop, 3.26) << p.ambient_C;
    }
    if (p.ambient_C == 0) copAtZero = cop;
    if (p.ambient_C > 0) {
      EXPECT_GT(cop, copAtZero);
    }
    const HeatPumpPoint full = atAmbient(b, p.ambient_C, 1);
    print(b, "full", p.ambient_C, full);
    const double hot = kCondenserInlet_C + kKelvin, cold = p.ambient_C + kKelvin;
    EXPECT_LT(cop, 0.7 * hot / (hot - cold)) << p.ambient_C;
    EXPECT_LT(full.heatingCop(), 0.7 * hot / (hot - cold)) << p.ambient_C;
  }
}

}  // namespace
}  // namespace tmsarch
