#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/sim/devices/HeatPumpCycle.h"
#include "core/sim/devices/R1234yf.h"

namespace tmsarch {
namespace {

constexpr double kKelvin = 273.15;

HeatPumpPoint solve(double demand, double condenserInlet, double evaporatorInlet, double gc, double ge,
                    const CompressorParameters& p = {}) {
  return solveHeatPump(p, demand, ExchangerSide{gc, condenserInlet}, ExchangerSide{ge, evaporatorInlet});
}

double relative(double a, double b) {
  return std::abs(a - b) / std::max({std::abs(a), std::abs(b), 1e-300});
}

void expectStopped(const HeatPumpPoint& r, HeatPumpLimit limit) {
  EXPECT_EQ(r.limit, limit);
  EXPECT_FALSE(r.running());
  EXPECT_EQ(r.speedShare, 0.0);
  EXPECT_EQ(r.condenser_W, 0.0);
  EXPECT_EQ(r.evaporator_W, 0.0);
  EXPECT_EQ(r.power_W, 0.0);
  EXPECT_EQ(r.massFlow_kg_per_s, 0.0);
  EXPECT_EQ(r.heatingCop(), 0.0);
  EXPECT_EQ(r.coolingCop(), 0.0);
}

TEST(HeatPumpCycle, OffWithoutDemandOrCoolantFlow) {
  expectStopped(solve(0, 20, 0, 800, 800), HeatPumpLimit::Off);
  expectStopped(solve(-0.5, 20, 0, 800, 800), HeatPumpLimit::Off);
  expectStopped(solve(std::nan(""), 20, 0, 800, 800), HeatPumpLimit::Off);
  expectStopped(solve(1, 20, 0, 0, 800), HeatPumpLimit::Off);  // no flow through the condenser
  expectStopped(solve(1, 20, 0, 800, 0), HeatPumpLimit::Off);  // no flow through the chiller
}

TEST(HeatPumpCycle, StoppedWhenNoSpeedSatisfiesTheCutOuts) {
  // Chiller coolant at the low-pressure limit, condenser coolant at the high one.
  expectStopped(solve(1, 20, -30, 800, 800), HeatPumpLimit::Evaporating);
  expectStopped(solve(1, 65, 0, 800, 800), HeatPumpLimit::Condensing);
}

// The compressor law written out in the test from the public property
// functions: refrigerant mass flow at speed share s.
double massFlow(const CompressorParameters& p, double s, double te, double tc) {
  const double ratio = r1234yf::saturationPressure_Pa(tc) / r1234yf::saturationPressure_Pa(te);
  const double etaV =
      std::clamp(p.volumetric_efficiency_nominal - p.volumetric_efficiency_slope * (ratio - 1), 0.3, 1.0);
  return etaV * r1234yf::vapourDensity_kg_per_m3(te) * p.displacement_cm3 * 1e-6 * s * p.max_speed_rpm / 60;
}

TEST(HeatPumpCycle, EveryGridPointBalancesAndRespectsTheLimits) {
  const CompressorParameters p;
  int points = 0, bySpeed = 0, byCondensing = 0, byEvaporating = 0, byFold = 0;
  for (double tci = -20; tci <= 60; tci += 10)
    for (double tei = -25; tei <= 40; tei += 5)
      for (double gc : {50.0, 200.0, 800.0, 3000.0})
        for (double ge : {50.0, 200.0, 800.0, 3000.0})
          for (double demand : {0.05, 0.3, 0.7, 1.0}) {
            const HeatPumpPoint r = solve(demand, tci, tei, gc, ge, p);
            SCOPED_TRACE(testing::Message()
                         << "tci " << tci << " tei " << tei << " gc " << gc << " ge " << ge << " demand " << demand);
            ASSERT_TRUE(r.running());
            ++points;
            const double tc = r.condensing_C, te = r.evaporating_C;
            EXPECT_GT(tc, tci);
            EXPECT_LT(te, tei);
            // Energy: compressor input ends up in the condenser coolant.
            EXPECT_LT(relative(r.condenser_W, r.evaporator_W + r.power_W), 1e-12);
            // Both exchanger balances and the compressor.
            EXPECT_LT(relative(r.condenser_W, gc * (tc - tci)), 1e-9);
            EXPECT_LT(relative(r.evaporator_W, ge * (tei - te)), 1e-9);
            const double dh = r1234yf::vapourEnthalpy_J_per_kg(te) - r1234yf::liquidEnthalpy_J_per_kg(tc);
            EXPECT_LT(relative(r.massFlow_kg_per_s, massFlow(p, r.speedShare, te, tc)), 1e-9);
            EXPECT_LT(relative(r.evaporator_W, r.massFlow_kg_per_s * dh), 1e-9);
            // The compressor: its work per kg over the refrigeration effect
            // gives the cooling COP, and the heating COP 1 + COP_cool stays
            // strictly below the Carnot heating COP.
            const double lift = tc - te;
            EXPECT_LT(relative(r.power_W, r.massFlow_kg_per_s * compressorWork_J_per_kg(p, te, tc)), 1e-9);
            EXPECT_LT(relative(r.heatingCop(), 1 + r.coolingCop()), 1e-12);
            if (lift > 0) {
              EXPECT_LT(r.heatingCop(), (tc + kKelvin) / lift);
            }
            // Limits.
            EXPECT_LE(r.power_W, p.max_power_W);
            EXPECT_LE(tc, p.max_condensing_C + 1e-9);
            EXPECT_GE(te, p.min_evaporating_C - 1e-9);
            EXPECT_LE(r.speedShare, demand * (1 + 1e-12));
            if (r.limit == HeatPumpLimit::Speed) {
              EXPECT_EQ(r.speedShare, demand);
              ++bySpeed;
            } else if (r.limit == HeatPumpLimit::Condensing) {
              // At the cut-out, or (a condenser far weaker than its chiller
              // side) at the fold below it where the compressor work starts
              // to outgrow what the condenser rejects.
              EXPECT_LE(tc, p.max_condensing_C + 1e-7);
              if (std::abs(tc - p.max_condensing_C) > 1e-7) ++byFold;
              ++byCondensing;
            } else if (r.limit == HeatPumpLimit::Evaporating) {
              EXPECT_NEAR(te, p.min_evaporating_C, 1e-7);
              ++byEvaporating;
            } else {
              ADD_FAILURE() << "limit " << static_cast<int>(r.limit);
            }
          }
  EXPECT_EQ(points, 9 * 14 * 16 * 4);
  // The grid reaches each limit the default compressor can reach (its 6 kW
  // rating is out of reach below the 65 degC cut-out, see PowerLimit below).
  EXPECT_GT(bySpeed, 0);
  EXPECT_GT(byCondensing, 0);
  EXPECT_GT(byEvaporating, 0);
  EXPECT_LT(byFold, byCondensing);
}

TEST(HeatPumpCycle, RaisingTheSpeedRaisesPowerAndLiftUntilALimitBinds) {
  for (auto [tci, tei, gc, ge] : std::vector<std::array<double, 4>>{
           {20, 0, 800, 800}, {40, -10, 800, 800}, {50, 30, 300, 3000}, {-10, -20, 200, 200}}) {
    SCOPED_TRACE(testing::Message() << tci << " " << tei << " " << gc << " " << ge);
    HeatPumpPoint last = solve(0.01, tci, tei, gc, ge);
    for (int i = 2; i <= 100; ++i) {
      const HeatPumpPoint r = solve(0.01 * i, tci, tei, gc, ge);
      EXPECT_GE(r.speedShare, last.speedShare);
      EXPECT_GE(r.power_W, last.power_W);
      EXPECT_GE(r.condensing_C, last.condensing_C);
      EXPECT_LE(r.evaporating_C, last.evaporating_C);
      EXPECT_GE(r.evaporator_W, last.evaporator_W);
      if (r.limit == HeatPumpLimit::Speed) {
        EXPECT_GT(r.power_W, last.power_W);
        EXPECT_GT(r.condensing_C, last.condensing_C);
        EXPECT_LT(r.evaporating_C, last.evaporating_C);
      }
      last = r;
    }
  }
}

TEST(HeatPumpCycle, CapacityFallsAsTheChillerCoolantGetsColder) {
  CompressorParameters limited;
  limited.max_power_W = 1500;
  for (const CompressorParameters& p : {CompressorParameters{}, limited})
    for (double demand : {0.3, 1.0}) {
      double last = solve(demand, 30, 40, 800, 800, p).evaporator_W;
      for (double tei = 39; tei >= -25; tei -= 1) {
        const double q = solve(demand, 30, tei, 800, 800, p).evaporator_W;
        EXPECT_LT(q, last) << tei << " " << demand;
        last = q;
      }
    }
}

// Pairs of operating points that differ only in one side's conductance
// (lower, next higher), over a grid of inlets, demands and the other side.
struct ConductancePair {
  HeatPumpPoint lower, higher;
  bool condenserSide;
};
std::vector<ConductancePair> conductancePairs(const CompressorParameters& p) {
  const std::vector<double> conductances{50, 100, 200, 400, 800, 1600, 3000};
  std::vector<ConductancePair> pairs;
  for (double demand : {0.05, 0.2, 0.5, 1.0})
    for (double tci = -20; tci <= 60; tci += 10)
      for (double tei = -25; tei <= 40; tei += 13)
        for (std::size_t i = 0; i + 1 < conductances.size(); ++i)
          for (double other : {50.0, 200.0, 800.0, 3000.0}) {
            const double lo = conductances[i], hi = conductances[i + 1];
            pairs.push_back({solve(demand, tci, tei, lo, other, p), solve(demand, tci, tei, hi, other, p), true});
            pairs.push_back({solve(demand, tci, tei, other, lo, p), solve(demand, tci, tei, other, hi, p), false});
          }
  return pairs;
}

TEST(HeatPumpCycle, LessCoolantFlowNeverGivesMoreChillerCapacity) {
  CompressorParameters limited;
  limited.max_power_W = 1500;
  for (const CompressorParameters& p : {CompressorParameters{}, limited})
    for (const ConductancePair& c : conductancePairs(p))
      EXPECT_LE(c.lower.evaporator_W, c.higher.evaporator_W * (1 + 1e-12))
          << c.condenserSide << " " << c.lower.condensing_C << " " << c.lower.evaporating_C;
}

TEST(HeatPumpCycle, LessCoolantFlowAtThePowerLimitGivesLessHeatAndAWorseCop) {
  CompressorParameters p;
  p.max_power_W = 1500;
  int compared = 0;
  for (const ConductancePair& c : conductancePairs(p)) {
    if (c.lower.limit != HeatPumpLimit::Power || c.higher.limit != HeatPumpLimit::Power) continue;
    ++compared;
    EXPECT_LE(c.lower.condenser_W, c.higher.condenser_W * (1 + 1e-12));
    EXPECT_LE(c.lower.heatingCop(), c.higher.heatingCop() * (1 + 1e-12));
  }
  EXPECT_GT(compared, 500);
}

TEST(HeatPumpCycle, LessCondenserFlowAtEqualSpeedNeverRaisesTheCop) {
  // At equal speed a weaker condenser raises T_c more than T_e, so the lift
  // grows; under the lift guard (lift < min_lift_K) the COP follows T_e only
  // and this does not hold.
  const CompressorParameters p;
  int compared = 0;
  for (const ConductancePair& c : conductancePairs(p)) {
    if (!c.condenserSide || c.lower.limit != HeatPumpLimit::Speed || c.higher.limit != HeatPumpLimit::Speed) continue;
    if (c.lower.condensing_C - c.lower.evaporating_C < p.min_lift_K) continue;
    if (c.higher.condensing_C - c.higher.evaporating_C < p.min_lift_K) continue;
    ++compared;
    EXPECT_LE(c.lower.heatingCop(), c.higher.heatingCop() * (1 + 1e-12));
  }
  EXPECT_GT(compared, 1000);
}

TEST(HeatPumpCycle, WhereLessCoolantFlowGivesMoreHeat) {
  // Not a monotone law, and pinned here so that a change of it is noticed:
  // (1) At equal speed with a weak chiller side, a weaker condenser adds
  //     compressor work and loses chiller heat. Under the former law (a fixed
  //     fraction of Carnot) the work won at this point and the condenser heat
  //     rose by 0.3 %; with the isentropic work it no longer does (-0.3 %).
  const HeatPumpPoint weak = solve(0.05, -15, -10, 50, 50), strong = solve(0.05, -15, -10, 100, 50);
  ASSERT_EQ(weak.limit, HeatPumpLimit::Speed);
  ASSERT_EQ(strong.limit, HeatPumpLimit::Speed);
  EXPECT_LT(weak.condenser_W, strong.condenser_W);
  EXPECT_GT(weak.condenser_W, 0.99 * strong.condenser_W);
  EXPECT_LT(weak.heatingCop(), strong.heatingCop());
  // (2) At the low-pressure cut-out the chiller heat is fixed by T_e = min, so
  //     a weaker condenser only adds compressor work, and a weaker chiller
  //     lowers the speed and with it the lift: a better COP at part load.
  const HeatPumpPoint hot = solve(1, -20, -15, 200, 100), cool = solve(1, -20, -15, 400, 100);
  ASSERT_EQ(hot.limit, HeatPumpLimit::Evaporating);
  EXPECT_EQ(hot.evaporator_W, cool.evaporator_W);
  EXPECT_GT(hot.condenser_W, cool.condenser_W);
  const HeatPumpPoint slow = solve(1, -20, -15, 400, 50), fast = solve(1, -20, -15, 400, 100);
  ASSERT_EQ(slow.limit, HeatPumpLimit::Evaporating);
  EXPECT_LT(slow.speedShare, fast.speedShare);
  EXPECT_GT(slow.heatingCop(), fast.heatingCop());
}

// An independent solution of the same equations: nested bisection on T_c
// (outer, condenser balance) and T_e (inner, evaporator balance at that T_c),
// through the public property functions.
struct BruteForce {
  double te, tc;
};
BruteForce bruteForce(const CompressorParameters& p, double s, double tci, double tei, double gc, double ge) {
  auto evaporating = [&](double tc) {
    double lo = -40, hi = tei;  // residual: compressor capacity minus chiller heat, rises with T_e
    for (int i = 0; i < 200; ++i) {
      const double te = 0.5 * (lo + hi);
      const double dh = r1234yf::vapourEnthalpy_J_per_kg(te) - r1234yf::liquidEnthalpy_J_per_kg(tc);
      (massFlow(p, s, te, tc) * dh - ge * (tei - te) > 0 ? hi : lo) = te;
    }
    return 0.5 * (lo + hi);
  };
  double lo = tci, hi = 80;
  for (int i = 0; i < 200; ++i) {
    const double tc = 0.5 * (lo + hi), te = evaporating(tc);
    const double qe = ge * (tei - te);
    const double dh = r1234yf::vapourEnthalpy_J_per_kg(te) - r1234yf::liquidEnthalpy_J_per_kg(tc);
    const double work = qe / dh * compressorWork_J_per_kg(p, te, tc);
    (gc * (tc - tci) - (qe + work) > 0 ? hi : lo) = tc;
  }
  const double tc = 0.5 * (lo + hi);
  return {evaporating(tc), tc};
}

TEST(HeatPumpCycle, MatchesAnIndependentBruteForceSolution) {
  const CompressorParameters p;
  for (auto [s, tci, tei, gc, ge] :
       std::vector<std::array<double, 5>>{{0.5, 20, 0, 800, 800}, {1.0, 40, -10, 800, 800}, {0.2, 45, 25, 250, 2000}}) {
    const HeatPumpPoint r = solve(s, tci, tei, gc, ge, p);
    ASSERT_EQ(r.limit, HeatPumpLimit::Speed);
    const BruteForce b = bruteForce(p, s, tci, tei, gc, ge);
    // Both converge to round-off (they agree to 1e-13 K); 1e-8 K leaves room
    // for a different compiler's arithmetic.
    EXPECT_NEAR(r.evaporating_C, b.te, 1e-8);
    EXPECT_NEAR(r.condensing_C, b.tc, 1e-8);
  }
}

TEST(HeatPumpCycle, PowerLimitHoldsTheRatedInput) {
  // The default compressor (33 cm3, 8600 rpm) draws at most about 4 kW below
  // the 65 degC cut-out, so the rating is lowered to make it bind.
  CompressorParameters p;
  p.max_power_W = 2000;
  const HeatPumpPoint r = solve(1.0, 30, 20, 3000, 3000, p);
  EXPECT_EQ(r.limit, HeatPumpLimit::Power);
  EXPECT_NEAR(r.power_W, 2000, 1e-6);
  EXPECT_LT(r.speedShare, 1.0);
  EXPECT_GT(r.speedShare, 0.5);
  // Asking for less than the limited speed runs at the request.
  const HeatPumpPoint slower = solve(r.speedShare * 0.9, 30, 20, 3000, 3000, p);
  EXPECT_EQ(slower.limit, HeatPumpLimit::Speed);
  EXPECT_LT(slower.power_W, 2000);
}

TEST(HeatPumpCycle, SameInputsGiveTheSameBitsWhateverCameBefore) {
  const HeatPumpPoint first = solve(0.63, 21, 3, 700, 900);
  solve(1.0, 60, 40, 3000, 50);
  solve(0.05, -20, -25, 50, 3000);
  const HeatPumpPoint again = solve(0.63, 21, 3, 700, 900);
  EXPECT_EQ(first.condensing_C, again.condensing_C);
  EXPECT_EQ(first.evaporating_C, again.evaporating_C);
  EXPECT_EQ(first.power_W, again.power_W);
}

// The hint only starts the search: from a hint at the point, near it, far
// from it, outside the bracket, marked as not speed-limited or NaN, the
// point is the one found without a hint to round-off (1e-10 K), over
// operating points on the speed, the power and the cut-out limits, and with
// condensers from far weaker to far stronger than the chiller side (the
// fold).
TEST(HeatPumpCycle, AHintChangesNothingButTheSearch) {
  const CompressorParameters p;
  int compared = 0;
  for (double demand : {0.05, 0.4, 1.0})
    for (auto [tci, tei] : std::vector<std::pair<double, double>>{{20, 0}, {40, -10}, {60, 40}, {30, 25}, {10, -19}})
      for (double g : {60.0, 150.0, 800.0, 3000.0}) {
        const ExchangerSide condenser{g, tci}, evaporator{800, tei};
        const HeatPumpPoint cold = solveHeatPump(p, demand, condenser, evaporator);
        const double te = cold.evaporating_C, tc = cold.condensing_C;
        const bool speed = cold.limit == HeatPumpLimit::Speed;
        for (const HeatPumpHint& hint : std::vector<HeatPumpHint>{{te, tc, speed},
                                                                  {te + 2e-4, tc - 3e-4, true},
                                                                  {te - 0.3, tc + 0.5, true},
                                                                  {te + 0.01, tc, false},
                                                                  {tei - 30.0, tci + 40.0, true},
                                                                  {tei + 5.0, tci - 5.0, true},
                                                                  {std::nan(""), tc, true},
                                                                  {}}) {
          const HeatPumpPoint warm = solveHeatPump(p, demand, condenser, evaporator, hint);
          SCOPED_TRACE(testing::Message() << demand << " " << tci << " " << tei << " " << g << " hint "
                                          << hint.evaporating_C << " " << hint.condensing_C);
          EXPECT_EQ(warm.limit, cold.limit);
          EXPECT_NEAR(warm.evaporating_C, cold.evaporating_C, 1e-10);
          EXPECT_NEAR(warm.condensing_C, cold.condensing_C, 1e-10);
          EXPECT_NEAR(warm.power_W, cold.power_W, 1e-7 * std::max(1.0, cold.power_W));
          EXPECT_NEAR(warm.speedShare, cold.speedShare, 1e-12);
          ++compared;
        }
      }
  EXPECT_EQ(compared, 3 * 5 * 4 * 8);
}

TEST(HeatPumpCycle, SmoothEnoughForFiniteDifferenceJacobians) {
  // The ODE solver differentiates the law by finite differences with steps
  // near 1e-6 K: a difference quotient at that step must match one at 1e-3 K.
  for (auto [demand, tci, tei] : std::vector<std::array<double, 3>>{{0.5, 20, 0}, {1.0, 40, -10}, {1.0, 60, 40}}) {
    auto heat = [&](double inlet) { return solve(demand, inlet, tei, 800, 800).condenser_W; };
    const double coarse = (heat(tci + 1e-3) - heat(tci - 1e-3)) / 2e-3;
    const double fine = (heat(tci + 1e-6) - heat(tci - 1e-6)) / 2e-6;
    EXPECT_NEAR(fine, coarse, 1e-4 * std::abs(coarse) + 1e-3) << tci;
  }
}

TEST(HeatPumpCycle, ExtremeInputsStayFiniteAndWithinTheLimits) {
  // Far outside the operating range (coolant -60..120 degC, conductances
  // 1e-3..1e6 W/K, demand down to 1e-9) the law still returns a finite,
  // balanced point. Balances are compared with the round-off of G * T.
  const CompressorParameters p;
  int running = 0;
  for (double tci = -60; tci <= 120; tci += 15)
    for (double tei = -60; tei <= 120; tei += 15)
      for (double gc : {1e-3, 1.0, 50.0, 3000.0, 1e6})
        for (double ge : {1e-3, 1.0, 50.0, 3000.0, 1e6})
          for (double demand : {1e-9, 1e-3, 0.5, 1.0}) {
            const HeatPumpPoint r = solve(demand, tci, tei, gc, ge, p);
            SCOPED_TRACE(testing::Message()
                         << "tci " << tci << " tei " << tei << " gc " << gc << " ge " << ge << " demand " << demand);
            ASSERT_TRUE(std::isfinite(r.condenser_W) && std::isfinite(r.evaporator_W) && std::isfinite(r.power_W));
            EXPECT_GE(r.power_W, 0.0);
            EXPECT_GE(r.evaporator_W, 0.0);
            EXPECT_LE(r.power_W, p.max_power_W * (1 + 1e-9));  // 1e-11 K in T_e at 1e6 W/K
            EXPECT_LE(r.speedShare, demand * (1 + 1e-12));
            if (!r.running()) continue;
            ++running;
            const double roundOff = 1e-12 * 200;  // K, on temperatures up to 120 degC
            // At the condensing bound the condenser balances to the bound's
            // location in T_e (1e-11 K) times the chiller conductance.
            const double atBound =
                r.limit == HeatPumpLimit::Condensing ? 1e-11 * ge * (1 + r.power_W / r.evaporator_W) : 0;
            EXPECT_NEAR(r.condenser_W, gc * (r.condensing_C - tci), 1e-9 * r.condenser_W + gc * roundOff + atBound);
            EXPECT_NEAR(r.evaporator_W, ge * (tei - r.evaporating_C), 1e-9 * r.evaporator_W + ge * roundOff);
            EXPECT_GE(r.evaporating_C, p.min_evaporating_C - 1e-9);
            // The condensing bound is located through T_e to 1e-11 K; with a
            // condenser 10^6 times weaker than the chiller that is 1e-5 K in T_c.
            EXPECT_LE(r.condensing_C, p.max_condensing_C + 1e-4);
          }
  EXPECT_GT(running, 5000);
}

TEST(HeatPumpCycle, ParameterErrorsNameTheFieldAndTheFix) {
  EXPECT_EQ(compressorParametersError(CompressorParameters{}), "");
  CompressorParameters p;
  p.isentropic_efficiency_peak = 1.2;
  EXPECT_EQ(compressorParametersError(p),
            "isentropic_efficiency = 1.2: use a value in (0, 1]; 0.6-0.7 is typical of a scroll");
  p = {};
  p.motor_efficiency = 0;
  EXPECT_EQ(compressorParametersError(p),
            "motor_efficiency = 0: use a value in (0, 1]; about 0.9 for motor and inverter");
  p = {};
  p.max_condensing_C = 90;
  EXPECT_EQ(compressorParametersError(p), "max_condensing_C = 90: the R1234yf table ends at 80 degC; use 80 or less");
  p = {};
  p.min_evaporating_C = -45;
  EXPECT_EQ(compressorParametersError(p),
            "min_evaporating_C = -45: the R1234yf table starts at -40 degC; use -40 or more");
  p = {};
  p.displacement_cm3 = 0;
  p.min_lift_K = 0;  // only the first problem is reported
  EXPECT_EQ(compressorParametersError(p), "displacement_cm3 = 0: give the swept volume per revolution, > 0");
}

TEST(HeatPumpCycle, DemandAboveOneRunsAtFullSpeed) {
  const HeatPumpPoint full = solve(1.0, 20, 0, 800, 800);
  const HeatPumpPoint over = solve(1.7, 20, 0, 800, 800);
  EXPECT_EQ(over.speedShare, 1.0);
  EXPECT_EQ(over.power_W, full.power_W);
}

}  // namespace
}  // namespace tmsarch
