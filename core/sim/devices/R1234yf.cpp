#include "core/sim/devices/R1234yf.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <utility>

#include "core/sim/devices/R1234yfCompressionTable.h"

namespace tmsarch::r1234yf {
namespace {

// Saturation states from the Richter et al. (2011) equation of state, IIR
// reference (see the header): T [degC], p [Pa], saturated vapour density
// [kg/m3], saturated liquid and vapour enthalpy [J/kg].
struct Node {
  double temperature_C, pressure_Pa, vapourDensity, liquidEnthalpy, vapourEnthalpy;
};
constexpr double kStep_K = 5;
constexpr std::array<Node, 25> kNodes{{
    {-40, 62366.647, 3.7945311, 151068.65, 336577.31}, {-35, 79038.783, 4.7371535, 156900.63, 339949.87},
    {-30, 99056.342, 5.8552572, 162810.66, 343322.58}, {-25, 122861.34, 7.1712161, 168800.24, 346690.9},
    {-20, 150920.5, 8.7092537, 174870.92, 350050.13},  {-15, 183723.83, 10.495674, 181024.35, 353395.3},
    {-10, 221783.26, 12.559169, 187262.31, 356721.1},  {-5, 265631.56, 14.931215, 193586.79, 360021.77},
    {0, 315821.38, 17.6466, 200000.01, 363290.91},     {5, 372924.64, 20.74409, 206504.5, 366521.25},
    {10, 437532.33, 24.267288, 213103.15, 369704.41},  {15, 510254.53, 28.26572, 219799.27, 372830.73},
    {20, 591720.97, 32.79623, 226596.63, 375889.16},   {25, 682582.11, 37.924793, 233499.58, 378867.23},
    {30, 783510.94, 43.72893, 240513.31, 381750.93},   {35, 895205.68, 50.301022, 247644.45, 384524.37},
    {40, 1018393.3, 57.752923, 254902, 387169.19},     {45, 1153833.7, 66.222586, 262298.47, 389663.43},
    {50, 1302325, 75.883799, 269851.19, 391979.98},    {55, 1464709.3, 86.961077, 277583.5, 394084.19},
    {60, 1641881.6, 99.753555, 285526.19, 395930.25},  {65, 1834804.7, 114.67573, 293719.94, 397455.32},
    {70, 2044535.1, 132.33241, 302220.87, 398568.8},   {75, 2272271.5, 153.67062, 311113.55, 399130.83},
    {80, 2519444.7, 180.33304, 320543.6, 398902.57},
}};
constexpr std::size_t kNodeCount = kNodes.size();
constexpr std::size_t kQuantities = 4;  // ln p, ln rho_g, h_f, h_g

// Fritsch-Carlson slopes on a uniform grid: the harmonic mean of the
// neighbouring secants where they agree in sign, zero at a local extremum;
// at the ends the one-sided three-point estimate, limited so that it keeps
// the sign of the end secant and cannot overshoot (Fritsch-Carlson 1980).
std::array<double, kNodeCount> pchipSlopes(const std::array<double, kNodeCount>& y) {
  std::array<double, kNodeCount - 1> secant{};
  for (std::size_t k = 0; k + 1 < kNodeCount; ++k) secant[k] = (y[k + 1] - y[k]) / kStep_K;
  std::array<double, kNodeCount> slope{};
  for (std::size_t k = 1; k + 1 < kNodeCount; ++k) {
    const double a = secant[k - 1], b = secant[k];
    slope[k] = a * b <= 0 ? 0.0 : 2.0 / (1.0 / a + 1.0 / b);
  }
  auto endSlope = [](double near, double far) {
    double m = (3.0 * near - far) / 2.0;
    if (m * near <= 0) return 0.0;
    if (near * far <= 0 && std::abs(m) > std::abs(3.0 * near)) m = 3.0 * near;
    return m;
  };
  slope.front() = endSlope(secant.front(), secant[1]);
  slope.back() = endSlope(secant.back(), secant[kNodeCount - 3]);
  return slope;
}

// Per interval and quantity, the cubic c0 + t (c1 + t (c2 + t c3)) in the
// local coordinate t = (T - T_k) / step in [0, 1]: four multiply-adds a value.
struct Table {
  std::array<std::array<std::array<double, 4>, kQuantities>, kNodeCount - 1> cubic{};
  SaturationLogs top;  // the last node, returned as stored rather than as t = 1 of the last cubic
  Table() {
    std::array<std::array<double, kNodeCount>, kQuantities> y{};
    for (std::size_t k = 0; k < kNodeCount; ++k) {
      y[0][k] = std::log(kNodes[k].pressure_Pa);
      y[1][k] = std::log(kNodes[k].vapourDensity);
      y[2][k] = kNodes[k].liquidEnthalpy;
      y[3][k] = kNodes[k].vapourEnthalpy;
    }
    for (std::size_t q = 0; q < kQuantities; ++q) {
      const std::array<double, kNodeCount> m = pchipSlopes(y[q]);
      for (std::size_t k = 0; k + 1 < kNodeCount; ++k) {
        const double y0 = y[q][k], y1 = y[q][k + 1];
        const double d0 = m[k] * kStep_K, d1 = m[k + 1] * kStep_K;
        // Cubic Hermite basis expanded in powers of t; at t = 0 it returns
        // y0 exactly, so node values come back unchanged.
        cubic[k][q] = {y0, d0, 3 * (y1 - y0) - 2 * d0 - d1, 2 * (y0 - y1) + d0 + d1};
      }
    }
    top = {y[0].back(), y[1].back(), y[2].back(), y[3].back()};
  }
};

const Table& table() {
  static const Table t;
  return t;
}

// The isentropic-compression quotient psi(T_e, T_c) as one bicubic Hermite
// patch per grid cell, from node values, first derivatives along each axis
// and the cross derivative. The derivatives are central differences (three-
// point one-sided at the edges) in grid units: psi is smooth and varies by a
// few per cent over the whole grid, so nothing needs limiting, and shared
// node data make the patches C1 across cell edges.
struct CompressionTable {
  static constexpr std::size_t kN = detail::kCompression.size();
  // cell[i][j][4 m + n]: coefficient of t^m u^n, t along T_e, u along T_c.
  std::array<std::array<std::array<double, 16>, kN - 1>, kN - 1> cell{};
  CompressionTable() {
    using Grid = std::array<std::array<double, kN>, kN>;
    auto derivative = [](auto&& at, std::size_t k) {
      if (k == 0) return 0.5 * (-3 * at(0) + 4 * at(1) - at(2));
      if (k == kN - 1) return 0.5 * (3 * at(kN - 1) - 4 * at(kN - 2) + at(kN - 3));
      return 0.5 * (at(k + 1) - at(k - 1));
    };
    Grid f{}, fx{}, fy{}, fxy{};
    for (std::size_t i = 0; i < kN; ++i)
      for (std::size_t j = 0; j < kN; ++j) f[i][j] = detail::kCompression[i][j].psi_J_per_kg;
    for (std::size_t i = 0; i < kN; ++i)
      for (std::size_t j = 0; j < kN; ++j) {
        fx[i][j] = derivative([&](std::size_t k) { return f[k][j]; }, i);
        fy[i][j] = derivative([&](std::size_t k) { return f[i][k]; }, j);
      }
    for (std::size_t i = 0; i < kN; ++i)
      for (std::size_t j = 0; j < kN; ++j) fxy[i][j] = derivative([&](std::size_t k) { return fy[k][j]; }, i);
    constexpr double m[4][4] = {{1, 0, 0, 0}, {0, 0, 1, 0}, {-3, 3, -2, -1}, {2, -2, 1, 1}};
    for (std::size_t i = 0; i + 1 < kN; ++i)
      for (std::size_t j = 0; j + 1 < kN; ++j) {
        const double g[4][4] = {{f[i][j], f[i][j + 1], fy[i][j], fy[i][j + 1]},
                                {f[i + 1][j], f[i + 1][j + 1], fy[i + 1][j], fy[i + 1][j + 1]},
                                {fx[i][j], fx[i][j + 1], fxy[i][j], fxy[i][j + 1]},
                                {fx[i + 1][j], fx[i + 1][j + 1], fxy[i + 1][j], fxy[i + 1][j + 1]}};
        for (int a = 0; a < 4; ++a)
          for (int b = 0; b < 4; ++b) {
            double sum = 0;
            for (int k = 0; k < 4; ++k)
              for (int l = 0; l < 4; ++l) sum += m[a][k] * g[k][l] * m[b][l];
            cell[i][j][4 * a + b] = sum;
          }
      }
  }
};

const CompressionTable& compressionTable() {
  static const CompressionTable t;
  return t;
}

// Grid coordinate of a temperature: the cell index and the offset in it.
std::pair<std::size_t, double> gridCell(double temperature_C) {
  const double x = (std::clamp(temperature_C, kMinTemperature_C, kMaxTemperature_C) - kMinTemperature_C) / kStep_K;
  const std::size_t k = std::min(static_cast<std::size_t>(x), kNodeCount - 2);
  return {k, x - static_cast<double>(k)};
}

}  // namespace

SaturationLogs saturationLogs(double temperature_C) {
  const Table& tab = table();
  // NaN would make the interval index undefined; pass it through instead so
  // the caller's state check sees it.
  if (std::isnan(temperature_C)) return {temperature_C, temperature_C, temperature_C, temperature_C};
  if (temperature_C >= kMaxTemperature_C) return tab.top;
  // Clamp (see the header) and locate: the grid is uniform, so the interval is
  // one division away.
  const double x = (std::clamp(temperature_C, kMinTemperature_C, kMaxTemperature_C) - kMinTemperature_C) / kStep_K;
  const std::size_t k = std::min(static_cast<std::size_t>(x), kNodeCount - 2);
  const double t = x - static_cast<double>(k);
  const auto& c = tab.cubic[k];
  auto eval = [t](const std::array<double, 4>& a) { return a[0] + t * (a[1] + t * (a[2] + t * a[3])); };
  return {eval(c[0]), eval(c[1]), eval(c[2]), eval(c[3])};
}

double saturationPressure_Pa(double temperature_C) {
  if (temperature_C >= kMaxTemperature_C) return kNodes.back().pressure_Pa;
  return std::exp(saturationLogs(temperature_C).lnPressure_Pa);
}
double vapourDensity_kg_per_m3(double temperature_C) {
  if (temperature_C >= kMaxTemperature_C) return kNodes.back().vapourDensity;
  return std::exp(saturationLogs(temperature_C).lnVapourDensity_kg_per_m3);
}
double liquidEnthalpy_J_per_kg(double temperature_C) {
  return saturationLogs(temperature_C).liquidEnthalpy_J_per_kg;
}
double vapourEnthalpy_J_per_kg(double temperature_C) {
  return saturationLogs(temperature_C).vapourEnthalpy_J_per_kg;
}

double isentropicRisePerLogRatio_J_per_kg(double evaporating_C, double condensing_C) {
  if (std::isnan(evaporating_C) || std::isnan(condensing_C)) return evaporating_C + condensing_C;
  const auto [i, t] = gridCell(evaporating_C);
  const auto [j, u] = gridCell(condensing_C);
  const std::array<double, 16>& a = compressionTable().cell[i][j];
  double value = 0;
  for (int m = 3; m >= 0; --m)
    value = value * t + (a[4 * m] + u * (a[4 * m + 1] + u * (a[4 * m + 2] + u * a[4 * m + 3])));
  return value;
}

}  // namespace tmsarch::r1234yf
