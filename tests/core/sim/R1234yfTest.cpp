#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "core/sim/devices/R1234yf.h"

namespace tmsarch {
namespace {

using namespace r1234yf;

struct State {
  double temperature_C, pressure_Pa, vapourDensity, liquidEnthalpy, vapourEnthalpy;
};

// The project's published 10 K table (physics data §1), as printed: kPa,
// kg/m3, kJ/kg.
constexpr std::array<State, 11> kPublished{{
    {-30, 99.06, 5.855, 162.81, 343.32},
    {-20, 150.92, 8.709, 174.87, 350.05},
    {-10, 221.78, 12.56, 187.26, 356.72},
    {0, 315.82, 17.65, 200.00, 363.29},
    {10, 437.53, 24.27, 213.10, 369.70},
    {20, 591.72, 32.80, 226.60, 375.89},
    {30, 783.51, 43.73, 240.51, 381.75},
    {40, 1018.4, 57.75, 254.90, 387.17},
    {50, 1302.3, 75.88, 269.85, 391.98},
    {60, 1641.9, 99.75, 285.53, 395.93},
    {65, 1834.8, 114.68, 293.72, 397.46},
}};

// Half a unit of the last printed digit of a published value.
double printedHalfUnit(double value) {
  if (value >= 1000) return 0.05;
  if (value >= 100) return 0.005;
  if (value >= 10) return 0.005;
  return 0.0005;
}

TEST(R1234yf, NodesReproduceThePublishedTable) {
  for (const State& s : kPublished) {
    SCOPED_TRACE(s.temperature_C);
    const double p_kPa = saturationPressure_Pa(s.temperature_C) / 1000;
    EXPECT_NEAR(p_kPa, s.pressure_Pa, printedHalfUnit(s.pressure_Pa) + 1e-9);
    const double rho = vapourDensity_kg_per_m3(s.temperature_C);
    // -10 degC is printed with two decimals only.
    EXPECT_NEAR(rho, s.vapourDensity, (s.temperature_C == -10 ? 0.005 : printedHalfUnit(s.vapourDensity)) + 1e-9);
    EXPECT_NEAR(liquidEnthalpy_J_per_kg(s.temperature_C) / 1000, s.liquidEnthalpy, 0.005 + 1e-9);
    EXPECT_NEAR(vapourEnthalpy_J_per_kg(s.temperature_C) / 1000, s.vapourEnthalpy, 0.005 + 1e-9);
  }
}

TEST(R1234yf, NodeValuesComeBackUnchanged) {
  // Nodes at -40, 0 and 80 degC (first, inner, last) of the 5 K table;
  // pressure and density pass through a log and an exp (a few ulps).
  EXPECT_NEAR(saturationPressure_Pa(-40) / 62366.647, 1.0, 2e-15);
  EXPECT_NEAR(vapourDensity_kg_per_m3(-40) / 3.7945311, 1.0, 2e-15);
  EXPECT_EQ(liquidEnthalpy_J_per_kg(-40), 151068.65);
  EXPECT_EQ(vapourEnthalpy_J_per_kg(-40), 336577.31);
  EXPECT_NEAR(saturationPressure_Pa(0) / 315821.38, 1.0, 2e-15);
  EXPECT_NEAR(vapourDensity_kg_per_m3(0) / 17.6466, 1.0, 2e-15);
  EXPECT_EQ(liquidEnthalpy_J_per_kg(0), 200000.01);  // IIR reference: 200 kJ/kg
  EXPECT_EQ(vapourEnthalpy_J_per_kg(0), 363290.91);
  EXPECT_EQ(saturationPressure_Pa(80), 2519444.7);
  EXPECT_EQ(vapourDensity_kg_per_m3(80), 180.33304);
  EXPECT_EQ(liquidEnthalpy_J_per_kg(80), 320543.6);
  EXPECT_EQ(vapourEnthalpy_J_per_kg(80), 398902.57);
}

// Mid-interval states solved from the Richter et al. (2011) equation of
// state (the same computation as the nodes), not used by the interpolation.
constexpr std::array<State, 24> kMidpoints{{
    {-37.5, 70311.158, 4.2452383, 153974.97, 338263.29}, {-32.5, 88602.354, 5.2729129, 159845.79, 341636.49},
    {-27.5, 110456.8, 6.4870365, 165795.41, 345007.58},  {-22.5, 136329.06, 7.910883, 171825.34, 348371.96},
    {-17.5, 166697.65, 9.5696831, 177937.18, 351724.8},  {-12.5, 202063.71, 11.490891, 184132.65, 355060.97},
    {-7.5, 242949.72, 13.704533, 190413.61, 358374.96},  {-2.5, 289898.48, 16.24367, 196782.16, 361660.72},
    {2.5, 343472.34, 19.144982, 203240.67, 364911.43},   {7.5, 404252.76, 22.449534, 209791.85, 368119.3},
    {12.5, 472840.23, 26.203737, 216438.8, 371275.33},   {17.5, 549854.57, 30.460581, 223185.04, 374369.18},
    {22.5, 635935.69, 35.281214, 230034.61, 377389.08},  {27.5, 731745.05, 40.737036, 236992.22, 380321.82},
    {32.5, 837967.86, 46.912513, 244063.71, 383152.51},  {37.5, 955316.2, 53.909081, 251256.74, 385864.13},
    {42.5, 1084533, 61.850655, 258581.91, 388436.68},    {47.5, 1226396.5, 70.891629, 266053.99, 390845.88},
    {52.5, 1381725.9, 81.228851, 273693.17, 393061.18},  {57.5, 1551388.6, 93.120361, 281526.28, 395042.92},
    {62.5, 1736310.9, 106.91633, 289588.63, 396737.74},  {67.5, 1937498.1, 123.11374, 297927.63, 398070.73},
    {72.5, 2156070, 142.46156, 306611.2, 398930.43},     {77.5, 2393326.1, 166.18781, 315748.15, 399136.88},
}};

TEST(R1234yf, MidpointsFollowTheEquationOfState) {
  // Up to 65 degC (the default condensing limit) the interpolation is within
  // 0.004 % in p and rho and 10 J/kg in h. Above 75 degC h_g passes its
  // maximum (near 77 degC), which the monotone interpolation places on the
  // 75 degC node: up to 50 J/kg there (0.01 %).
  for (const State& s : kMidpoints) {
    SCOPED_TRACE(s.temperature_C);
    const bool nearTheTop = s.temperature_C > 65;
    EXPECT_NEAR(saturationPressure_Pa(s.temperature_C) / s.pressure_Pa, 1.0, nearTheTop ? 1e-4 : 4e-5);
    EXPECT_NEAR(vapourDensity_kg_per_m3(s.temperature_C) / s.vapourDensity, 1.0, nearTheTop ? 5e-4 : 4e-5);
    EXPECT_NEAR(liquidEnthalpy_J_per_kg(s.temperature_C), s.liquidEnthalpy, nearTheTop ? 50.0 : 10.0);
    EXPECT_NEAR(vapourEnthalpy_J_per_kg(s.temperature_C), s.vapourEnthalpy, nearTheTop ? 50.0 : 10.0);
  }
}

// CoolProp's saturation ancillaries for the same equation of state:
// X = X_r exp((T_r / T) sum n_i theta^t_i), theta = 1 - T / T_r, T_r = 367.85 K.
double ancillary(double temperature_C, double reducing, const std::array<double, 6>& n,
                 const std::array<double, 6>& t) {
  const double T = temperature_C + 273.15, Tr = 367.85, theta = 1 - T / Tr;
  double sum = 0;
  for (std::size_t i = 0; i < n.size(); ++i) sum += n[i] * std::pow(theta, t[i]);
  return reducing * std::exp(Tr / T * sum);
}
double ancillaryPressure_Pa(double temperature_C) {
  return ancillary(temperature_C, 3382200.0,
                   {0.21867168915151047, -6.7020534970313275, -3.9344883544124443, 39309.745547798695,
                    18.183182049398066, -3883.103380695622},
                   {0.728, 0.961, 3.78, 17.277, 7.967, 14.02});
}
double ancillaryVapourDensity(double temperature_C) {
  const double molarMass = 0.1140415928;
  return molarMass * ancillary(temperature_C, 4170.0,
                               {-3.24158284550283, 2.612924555839616, -26.216566273272992, 115.70400813769207,
                                -101.3078910128961, 9.031472717572315},
                               {0.398, 0.952, 1.466, 2.053, 2.242, 4.989});
}

TEST(R1234yf, MidpointsAgreeWithTheAncillaryEquations) {
  for (const State& s : kMidpoints) {
    SCOPED_TRACE(s.temperature_C);
    EXPECT_NEAR(saturationPressure_Pa(s.temperature_C) / ancillaryPressure_Pa(s.temperature_C), 1.0, 5e-3);
    EXPECT_NEAR(vapourDensity_kg_per_m3(s.temperature_C) / ancillaryVapourDensity(s.temperature_C), 1.0, 5e-3);
  }
}

TEST(R1234yf, MonotoneWhereTheFluidIs) {
  // p, rho_g and h_f rise with temperature everywhere; h_g rises up to its
  // maximum, which the interpolation puts on the 75 degC node (the fluid's is
  // near 77 degC, see above), and falls after it.
  double last_p = 0, last_rho = 0, last_hf = 0, last_hg = 0, hgMaxAt = 0, hgMax = 0;
  for (int i = 0; i <= 12000; ++i) {
    const double T = -40 + 0.01 * i;
    const double p = saturationPressure_Pa(T), rho = vapourDensity_kg_per_m3(T);
    const double hf = liquidEnthalpy_J_per_kg(T), hg = vapourEnthalpy_J_per_kg(T);
    if (i > 0) {
      ASSERT_GT(p, last_p) << T;
      ASSERT_GT(rho, last_rho) << T;
      ASSERT_GT(hf, last_hf) << T;
      if (T <= 75) {
        ASSERT_GT(hg, last_hg) << T;
      }
    }
    if (hg > hgMax) hgMax = hg, hgMaxAt = T;
    last_p = p, last_rho = rho, last_hf = hf, last_hg = hg;
  }
  EXPECT_NEAR(hgMaxAt, 75.0, 1e-9);
  EXPECT_LT(vapourEnthalpy_J_per_kg(80), hgMax);
}

TEST(R1234yf, SlopesAreContinuousAtTheNodes) {
  // C1: one-sided difference quotients agree at every inner node, up to the
  // curvature term h * y'' (|y''| < 1000 per K^2 for every quantity here).
  const double h = 1e-5;
  for (int k = 1; k < 24; ++k) {
    const double T = -40 + 5.0 * k;
    SCOPED_TRACE(T);
    auto check = [&](double (*f)(double), double tolerance) {
      const double left = (f(T) - f(T - h)) / h, right = (f(T + h) - f(T)) / h;
      EXPECT_NEAR(left, right, tolerance * std::abs(left) + h * 1000);
    };
    check(saturationPressure_Pa, 1e-4);
    check(vapourDensity_kg_per_m3, 1e-4);
    check(liquidEnthalpy_J_per_kg, 1e-4);
    check(vapourEnthalpy_J_per_kg, 1e-3);
  }
}

TEST(R1234yf, ClampsToTheEndValuesOutsideTheTable) {
  EXPECT_EQ(saturationPressure_Pa(-55), saturationPressure_Pa(-40));
  EXPECT_EQ(vapourDensity_kg_per_m3(-41), vapourDensity_kg_per_m3(-40));
  EXPECT_EQ(liquidEnthalpy_J_per_kg(90), liquidEnthalpy_J_per_kg(80));
  EXPECT_EQ(vapourEnthalpy_J_per_kg(120), vapourEnthalpy_J_per_kg(80));
  EXPECT_TRUE(std::isnan(saturationPressure_Pa(std::nan(""))));
  EXPECT_TRUE(std::isnan(liquidEnthalpy_J_per_kg(std::nan(""))));
}

TEST(R1234yf, LogarithmsMatchTheProperties) {
  for (double T : {-33.3, 1.7, 64.9}) {
    const SaturationLogs s = saturationLogs(T);
    EXPECT_DOUBLE_EQ(std::exp(s.lnPressure_Pa), saturationPressure_Pa(T));
    EXPECT_DOUBLE_EQ(std::exp(s.lnVapourDensity_kg_per_m3), vapourDensity_kg_per_m3(T));
    EXPECT_EQ(s.liquidEnthalpy_J_per_kg, liquidEnthalpy_J_per_kg(T));
    EXPECT_EQ(s.vapourEnthalpy_J_per_kg, vapourEnthalpy_J_per_kg(T));
  }
}

double isentropicRise(double te, double tc) {
  return isentropicRisePerLogRatio_J_per_kg(te, tc) *
         (saturationLogs(tc).lnPressure_Pa - saturationLogs(te).lnPressure_Pa);
}

// Off the grid (cell centres), against the equation of state evaluated by
// core/sim/devices/r1234yf_compression.py's own functions: the isentropic
// rise from saturated vapour at T_e to p_sat(T_c). The last two end wet
// and superheated respectively; (-22.5, -17.5) is a small lift.
TEST(R1234yf, IsentropicRiseMatchesTheEquationOfStateBetweenNodes) {
  struct Check {
    double te, tc, rise_J_per_kg;
  };
  for (const Check& c : {Check{-12.5, 47.5, 31875.2}, Check{-27.5, 32.5, 35872.8}, Check{2.5, 62.5, 28206},
                         Check{12.5, 27.5, 7843.79}, Check{-37.5, 77.5, 60934.3}, Check{-22.5, -17.5, 3486.2}}) {
    EXPECT_NEAR(isentropicRise(c.te, c.tc), c.rise_J_per_kg, 2e-4 * c.rise_J_per_kg) << c.te << " " << c.tc;
  }
}

TEST(R1234yf, IsentropicRiseVanishesAtZeroLiftAndGrowsWithIt) {
  for (double te = -40; te <= 75; te += 2.3) {
    EXPECT_EQ(isentropicRise(te, te), 0.0) << te;
    double previous = 0;
    for (double tc = te + 0.1; tc <= 80; tc += 0.7) {
      const double rise = isentropicRise(te, tc);
      EXPECT_GT(rise, previous) << te << " " << tc;
      previous = rise;
    }
  }
  // At fixed T_c a warmer suction needs less work.
  for (double tc = -20; tc <= 80; tc += 3.1)
    for (double te = -40; te + 0.1 < tc; te += 0.9) EXPECT_GT(isentropicRise(te, tc), isentropicRise(te + 0.9, tc));
}

}  // namespace
}  // namespace tmsarch
