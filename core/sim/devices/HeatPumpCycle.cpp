#include "core/sim/devices/HeatPumpCycle.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

#include "core/sim/devices/R1234yf.h"

// Modelling choices (docs/method.md#heat-pump):
// - The refrigerant leaves the evaporator as saturated vapour at T_e and the
//   condenser as saturated liquid at T_c (no superheat, no subcooling): the
//   two are a few kelvin in a tuned automotive loop and would need a valve
//   controller model of their own; their effects on capacity are small next
//   to the uncertainty of the volumetric and isentropic efficiencies.
// - Each exchanger side holds the refrigerant at one saturation temperature,
//   so the coolant-side effectiveness law Q = G (T_in - T_sat) is exact for
//   it; superheat and subcooling zones are neglected as above.
// - The compressor work is the isentropic enthalpy rise from the suction
//   state to the condensing pressure (R1234yf's equation of state, tabulated)
//   over an isentropic efficiency that depends on the pressure ratio and a
//   motor-and-inverter efficiency. The scroll maps this rests on vary by a
//   few per cent with speed inside their tested range and say nothing above
//   it, so the efficiency is a function of the pressure ratio alone; that
//   keeps the work per kg a function of T_e and T_c only. The lift guard
//   computes the work for a lift of at least min_lift_K, so a compressor
//   always does work.
// - Capacity follows from the swept volume, the suction (saturated vapour)
//   density and a volumetric efficiency falling with the pressure ratio.
//
// Solution: at a given T_e the evaporator balance fixes Q_e = G_e (T_e,in -
// T_e), and the condenser balance G_c (T_c - T_c,in) = Q_e (1 + w(T_e, T_c)),
// w = work per unit refrigeration effect, fixes T_c(T_e) by an inner root
// search (w rises with T_c; from T_c,in + Q_e / G_c, where the residual is the
// work, up to the high-pressure cut-out). The speed that produces that Q_e,
// s(T_e) = Q_e / (m_r dh per unit speed), falls monotonically as T_e rises
// (less Q_e, more suction density, smaller pressure ratio, larger dh), and so
// do T_c(T_e) and P(T_e). Each limit (T_e >= min, T_c <= max, P <= max) is
// therefore a lower bound on T_e, and the operating T_e is the largest of
// these bounds and the T_e of the requested speed.
//
// What less coolant flow (a lower G) does, as the tests pin down: it never
// raises the chiller heat Q_e; at the power limit it lowers both the
// condenser heat and the COP; at equal speed a lower G_c never raises the
// COP above the lift guard. It is not monotone everywhere, and should not be
// asserted as such: at a cut-out a lower G on either side lowers the speed,
// hence the lift and the pressure ratio, and gives a better part-load COP
// (more so than under a fixed fraction of Carnot, since the isentropic
// efficiency rises as the ratio falls); and with a condenser far weaker than
// its chiller side the condenser balance folds (see Cycle::feasibility).

namespace tmsarch {
namespace {

// Step (or bracket width) at which a root search stops: far below any
// temperature difference the thermal model resolves, yet several hundred ulps
// at 80 degC, so round-off cannot stall it.
constexpr double kTolerance_K = 1e-11;
// The lift guard never goes below this, so the COP stays finite even when a
// parameter file sets min_lift_K = 0.
constexpr double kSmallestLift_K = 0.1;
// The warm start trusts the stable branch only where the condenser residual
// falls with T_c by at least this share of the condenser conductance.
constexpr double kStableMargin = 0.05;

// Root of a function that falls through zero on [lo, hi] (f(lo) > 0 > f(hi)):
// Anderson-Bjorck regula falsi, which converges superlinearly without
// derivatives and never leaves the bracket. Near the root the iterates
// approach it from one side, so convergence is judged by the step, not by the
// bracket width; an interpolation that rounds onto an end means that end's
// residual is at round-off level, so that end is the root.
template <class F>
double fallingRoot(const F& f, double lo, double flo, double hi, double fhi) {
  int sameSide = 0;  // +1: the last step replaced lo, -1: hi
  double previous = std::numeric_limits<double>::quiet_NaN();
  for (int iteration = 0; iteration < 100 && hi - lo > kTolerance_K; ++iteration) {
    const double x = (lo * fhi - hi * flo) / (fhi - flo);
    if (x <= lo) return lo;
    if (x >= hi) return hi;
    const double fx = f(x);
    if (std::isnan(fx)) return fx;
    if (fx == 0 || std::abs(x - previous) <= kTolerance_K) return x;
    previous = x;
    if (fx > 0) {
      if (sameSide == 1) {
        const double m = 1 - fx / flo;
        fhi *= m > 0 ? m : 0.5;
      }
      lo = x, flo = fx, sameSide = 1;
    } else {
      if (sameSide == -1) {
        const double m = 1 - fx / fhi;
        flo *= m > 0 ? m : 0.5;
      }
      hi = x, fhi = fx, sameSide = -1;
    }
  }
  return 0.5 * (lo + hi);
}

// The root of a function falling on [lo, hi] near `guess`, found by
// bracketing it from the guess with steps growing from kWarmStep_K and then
// as fallingRoot does; empty when f(lo) <= 0 (no root above lo). Without a
// usable guess it brackets [lo, hi] whole, as fallingRoot alone would.
constexpr double kWarmStep_K = 1e-3;
template <class F>
std::optional<double> fallingRootNear(const F& f, double lo, double hi, double guess) {
  auto whole = [&]() -> std::optional<double> {
    const double flo = f(lo);
    if (!(flo > 0)) return std::nullopt;
    return fallingRoot(f, lo, flo, hi, f(hi));
  };
  if (!(guess > lo && guess < hi)) return whole();
  const double fg = f(guess);
  if (std::isnan(fg)) return whole();
  if (fg == 0) return guess;
  double step = kWarmStep_K;
  if (fg > 0) {
    for (double a = guess, fa = fg;; step *= 8) {
      const double b = std::min(a + step, hi);
      const double fb = f(b);
      if (std::isnan(fb)) return whole();
      if (fb <= 0) return fb == 0 ? b : fallingRoot(f, a, fa, b, fb);
      if (b >= hi) return hi;  // f(hi) > 0: the root is at the end
      a = b, fa = fb;
    }
  }
  for (double b = guess, fb = fg;; step *= 8) {
    const double a = std::max(b - step, lo);
    const double fa = f(a);
    if (std::isnan(fa)) return whole();
    if (fa > 0) return fallingRoot(f, a, fa, b, fb);
    if (a <= lo) return std::nullopt;
    b = a, fb = fa;
  }
}

// The compression as a function of T_e and the T_c the work is computed
// with (the lift guard already applied): pressure ratio, isentropic rise and
// electric work per kg.
struct Work {
  double lnRatio, workPerKg;
};
// c is the saturation state at tcWork; lnBest = ln(isentropic_best_ratio).
Work work(const CompressorParameters& p, double lnBest, const r1234yf::SaturationLogs& e,
          const r1234yf::SaturationLogs& c, double te, double tcWork) {
  const double lnRatio = c.lnPressure_Pa - e.lnPressure_Pa;
  const double rise = r1234yf::isentropicRisePerLogRatio_J_per_kg(te, tcWork) * lnRatio;
  const double offBest = lnRatio - lnBest;
  const double etaIs = p.isentropic_efficiency_peak * std::exp(-p.isentropic_falloff * offBest * offBest);
  return {lnRatio, rise / (etaIs * p.motor_efficiency)};
}

class Cycle {
 public:
  Cycle(const CompressorParameters& p, const ExchangerSide& condenser, const ExchangerSide& evaporator)
      : p_(p),
        lift_(std::max(p.min_lift_K, kSmallestLift_K)),
        lnBest_(std::log(p.isentropic_best_ratio)),
        gc_(condenser.conductance_W_per_K),
        tci_(condenser.inlet_C),
        ge_(evaporator.conductance_W_per_K),
        tei_(evaporator.inlet_C),
        maxCondensing_(std::min(p.max_condensing_C, r1234yf::kMaxTemperature_C)),
        sweptAtFullSpeed_m3_per_s_(p.displacement_cm3 * 1e-6 * p.max_speed_rpm / 60.0) {}

  double evaporatorHeat(double te) const { return ge_ * (tei_ - te); }

  // Compressor input per unit chiller heat at (te, tc): electric work per kg
  // over the refrigeration effect h_g(T_e) - h_f(T_c). e and c are the
  // saturation states at te and tc: one look-up at tc serves both the liquid
  // enthalpy and, above the lift guard (the usual case), the condensing
  // pressure.
  double workRatio(const r1234yf::SaturationLogs& e, const r1234yf::SaturationLogs& c, double te, double tc) const {
    const double effect = e.vapourEnthalpy_J_per_kg - c.liquidEnthalpy_J_per_kg;
    const double tcWork = te + lift_;
    const double w = tc >= tcWork ? work(p_, lnBest_, e, c, te, tc).workPerKg
                                  : work(p_, lnBest_, e, r1234yf::saturationLogs(tcWork), te, tcWork).workPerKg;
    return w / effect;
  }
  double workRatio(const r1234yf::SaturationLogs& e, double te, double tc) const {
    return workRatio(e, r1234yf::saturationLogs(tc), te, tc);
  }

  // Whether the condenser can balance at te: the smallest condenser
  // residual (heat the cycle must reject minus heat the coolant takes) over
  // T_c from T_c,in + Q_e / G_c to the high-pressure cut-out, <= 0 exactly
  // when a balance exists below the cut-out. Falls as te rises (less chiller
  // heat and less lift at every T_c, and a wider range). The residual is
  // convex in T_c: the work per unit chiller heat grows ever faster with the
  // pressure ratio. Usually it still falls at the cut-out, and its value
  // there is the minimum; with a condenser far weaker than its chiller side
  // it turns upwards before the cut-out, and the minimum is interior (a fold:
  // beyond it the compressor work outgrows what the condenser rejects).
  double feasibility(double te) const { return lowestExcess(r1234yf::saturationLogs(te), te).value; }

  // Condensing temperature from the condenser balance at evaporating
  // temperature te: the smallest T_c that balances (the stable branch), by a
  // bracketed root search between the start of the range and the minimum of
  // the residual. Where nothing balances (te below the condensing bound, or
  // at the bound by round-off of its location) it is the T_c of the smallest
  // residual, the nearest to a balance; so T_c(T_e) is continuous.
  double condensing(double te) const {
    const r1234yf::SaturationLogs e = r1234yf::saturationLogs(te);
    // At lo the coolant takes only Q_e, so the residual there is the work.
    const double lo = tci_ + evaporatorHeat(te) / gc_;
    if (!(lo < maxCondensing_)) return maxCondensing_;
    const double flo = excess(e, te, lo);
    if (!(flo > 0)) return lo;
    const Minimum m = lowestExcess(e, te);
    if (!(m.value < 0)) return m.tc;
    return fallingRoot([&](double tc) { return excess(e, te, tc); }, lo, flo, m.tc, m.value);
  }

  double power(double te, double tc) const {
    return evaporatorHeat(te) * workRatio(r1234yf::saturationLogs(te), te, tc);
  }

  // The two balances at once, sharing their property look-ups: the chiller
  // heat minus what the compressor at speed share `share` moves, and the
  // condenser residual (excess()); both zero at a speed-limited point.
  struct Residuals {
    double capacity, condenser;
  };
  Residuals residuals(double te, double tc, double share) const {
    const r1234yf::SaturationLogs e = r1234yf::saturationLogs(te);
    const r1234yf::SaturationLogs c = r1234yf::saturationLogs(tc);
    const Compression k = compression(e, c);
    return {evaporatorHeat(te) - share * k.massFlowPerShare * k.refrigerationEffect, excess(e, c, te, tc)};
  }

  // The speed-limited point near (te0, tc0) by Newton's method on both
  // balances with the Jacobian taken once at the start (the chord method:
  // from millikelvin away each step gains about three digits). Empty when it
  // does not converge, or when the condenser residual does not fall clearly
  // with T_c there (near the fold the stable branch is in doubt; the
  // bracketed searches then decide).
  std::optional<std::pair<double, double>> speedPointNear(double te0, double tc0, double share) const {
    constexpr double kStep_K = 1e-6;
    constexpr int kMaxSteps = 12;
    Residuals f = residuals(te0, tc0, share);
    const Residuals byTe = residuals(te0 + kStep_K, tc0, share), byTc = residuals(te0, tc0 + kStep_K, share);
    const double a = (byTe.capacity - f.capacity) / kStep_K, b = (byTc.capacity - f.capacity) / kStep_K;
    const double c = (byTe.condenser - f.condenser) / kStep_K, d = (byTc.condenser - f.condenser) / kStep_K;
    const double det = a * d - b * c;
    if (!(d < -kStableMargin * gc_) || !std::isfinite(det) || det == 0) return std::nullopt;
    double te = te0, tc = tc0;
    for (int step = 0; step < kMaxSteps; ++step) {
      const double dte = -(d * f.capacity - b * f.condenser) / det;
      const double dtc = -(a * f.condenser - c * f.capacity) / det;
      te += dte;
      tc += dtc;
      if (!std::isfinite(te) || !std::isfinite(tc)) return std::nullopt;
      if (std::abs(dte) <= kTolerance_K && std::abs(dtc) <= kTolerance_K) return std::pair{te, tc};
      f = residuals(te, tc, share);
    }
    return std::nullopt;
  }

  // Refrigerant mass flow per unit speed share and the refrigeration effect.
  struct Compression {
    double massFlowPerShare, refrigerationEffect;
  };
  Compression compression(const r1234yf::SaturationLogs& e, const r1234yf::SaturationLogs& c) const {
    const double ratio = std::exp(c.lnPressure_Pa - e.lnPressure_Pa);
    const double etaV =
        std::clamp(p_.volumetric_efficiency_nominal - p_.volumetric_efficiency_slope * (ratio - 1), 0.3, 1.0);
    const double density = std::exp(e.lnVapourDensity_kg_per_m3);
    return {etaV * density * sweptAtFullSpeed_m3_per_s_, e.vapourEnthalpy_J_per_kg - c.liquidEnthalpy_J_per_kg};
  }
  Compression compression(double te, double tc) const {
    return compression(r1234yf::saturationLogs(te), r1234yf::saturationLogs(tc));
  }

 private:
  double excess(const r1234yf::SaturationLogs& e, const r1234yf::SaturationLogs& c, double te, double tc) const {
    const double qe = evaporatorHeat(te);
    return qe * (1 + workRatio(e, c, te, tc)) - gc_ * (tc - tci_);
  }
  double excess(const r1234yf::SaturationLogs& e, double te, double tc) const {
    return excess(e, r1234yf::saturationLogs(tc), te, tc);
  }

  struct Minimum {
    double tc, value;
  };
  // See feasibility(). Whether the residual still falls at the cut-out is
  // judged over a fixed 1e-4 K, so the answer depends on the arguments only;
  // an interior minimum is found by golden section to 1e-10 K.
  Minimum lowestExcess(const r1234yf::SaturationLogs& e, double te) const {
    const double lo = tci_ + evaporatorHeat(te) / gc_, hi = maxCondensing_;
    const double fhi = excess(e, te, hi);
    if (!(lo < hi) || excess(e, te, hi - 1e-4) >= fhi) return {hi, fhi};
    const double g = 0.5 * (std::sqrt(5.0) - 1);
    double a = lo, b = hi, x1 = b - g * (b - a), x2 = a + g * (b - a);
    double f1 = excess(e, te, x1), f2 = excess(e, te, x2);
    while (b - a > 1e-10) {
      if (f1 < f2) {
        b = x2, x2 = x1, f2 = f1, x1 = b - g * (b - a), f1 = excess(e, te, x1);
      } else {
        a = x1, x1 = x2, f1 = f2, x2 = a + g * (b - a), f2 = excess(e, te, x2);
      }
    }
    const double x = 0.5 * (a + b);
    return {x, excess(e, te, x)};
  }

  const CompressorParameters& p_;
  double lift_, lnBest_, gc_, tci_, ge_, tei_, maxCondensing_, sweptAtFullSpeed_m3_per_s_;
};

HeatPumpPoint pointAt(const Cycle& cycle, HeatPumpLimit limit, double te, double tc, double share) {
  HeatPumpPoint point;
  point.limit = limit;
  point.evaporating_C = te;
  point.condensing_C = tc;
  const Cycle::Compression c = cycle.compression(te, tc);
  point.evaporator_W = cycle.evaporatorHeat(te);
  point.power_W = cycle.power(te, tc);
  point.condenser_W = point.evaporator_W + point.power_W;
  point.massFlow_kg_per_s = point.evaporator_W / c.refrigerationEffect;
  point.speedShare = limit == HeatPumpLimit::Speed ? share : point.massFlow_kg_per_s / c.massFlowPerShare;
  return point;
}

HeatPumpPoint stopped(HeatPumpLimit limit) {
  HeatPumpPoint point;
  point.limit = limit;
  return point;
}

}  // namespace

HeatPumpPoint solveHeatPump(const CompressorParameters& p, double demand, const ExchangerSide& condenser,
                            const ExchangerSide& evaporator, const HeatPumpHint& hint) {
  if (!(demand > 0) || !(condenser.conductance_W_per_K > 0) || !(evaporator.conductance_W_per_K > 0))
    return stopped(HeatPumpLimit::Off);
  const double share = std::min(demand, 1.0);
  const Cycle cycle(p, condenser, evaporator);
  const double tei = evaporator.inlet_C;
  // The limits are kept inside the property table so that the cycle never
  // reads clamped (constant) properties at a bound.
  const double minEvaporating = std::max(p.min_evaporating_C, r1234yf::kMinTemperature_C);
  const double maxCondensing = std::min(p.max_condensing_C, r1234yf::kMaxTemperature_C);
  // No speed at all satisfies the cut-outs: the evaporator coolant is already
  // at or below the low-pressure limit, or the condenser coolant at or above
  // the high-pressure limit.
  if (!(tei > minEvaporating)) return stopped(HeatPumpLimit::Evaporating);
  if (!(condenser.inlet_C < maxCondensing)) return stopped(HeatPumpLimit::Condensing);

  // From a nearby speed-limited point, the point of the requested speed by
  // Newton's method; it is that point exactly when it lies inside the
  // cut-outs and the rating (a balance below the high-pressure cut-out means
  // T_e lies above the condensing bound, see the file comment). Otherwise
  // the bracketed searches below decide.
  if (hint.speedLimited && std::isfinite(hint.evaporating_C) && std::isfinite(hint.condensing_C))
    if (const auto near = cycle.speedPointNear(hint.evaporating_C, hint.condensing_C, share)) {
      const auto [te, tc] = *near;
      if (te > minEvaporating && te < tei && tc < maxCondensing && cycle.power(te, tc) <= p.max_power_W)
        return pointAt(cycle, HeatPumpLimit::Speed, te, tc, share);
    }

  // Lower bounds on T_e from the cut-outs (see the file comment). The
  // condensing bound also keeps the search below clear of the T_e where the
  // condenser balance has no solution.
  double lowest = minEvaporating;
  HeatPumpLimit limit = HeatPumpLimit::Evaporating;
  const double excessAtLowest = cycle.feasibility(lowest);
  if (excessAtLowest > 0) {
    lowest = fallingRoot([&](double te) { return cycle.feasibility(te); }, lowest, excessAtLowest, tei,
                         cycle.feasibility(tei));
    limit = HeatPumpLimit::Condensing;
  }

  // The requested speed, unless the cut-outs allow less: a request below the
  // speed at the bound runs at the request, with T_e between bound and inlet.
  auto capacityExcess = [&](double te) {
    const Cycle::Compression c = cycle.compression(te, cycle.condensing(te));
    return cycle.evaporatorHeat(te) - share * c.massFlowPerShare * c.refrigerationEffect;
  };
  double te = lowest;
  if (const std::optional<double> root = fallingRootNear(capacityExcess, lowest, tei, hint.evaporating_C)) {
    te = *root;
    limit = HeatPumpLimit::Speed;
  }

  // Power falls as T_e rises, so it binds exactly when that point draws more
  // than the rating; searched last because with the default rating it rarely
  // binds.
  auto powerExcess = [&](double t) { return cycle.power(t, cycle.condensing(t)) - p.max_power_W; };
  const double powerAtPoint = powerExcess(te);
  if (powerAtPoint > 0) {
    te = fallingRoot(powerExcess, te, powerAtPoint, tei, -p.max_power_W);
    limit = HeatPumpLimit::Power;
  }

  return pointAt(cycle, limit, te, cycle.condensing(te), share);
}

double isentropicEfficiency(const CompressorParameters& p, double pressureRatio) {
  const double offBest = std::log(pressureRatio / p.isentropic_best_ratio);
  return p.isentropic_efficiency_peak * std::exp(-p.isentropic_falloff * offBest * offBest);
}

double compressorWork_J_per_kg(const CompressorParameters& p, double evaporating_C, double condensing_C) {
  const double lift = std::max(p.min_lift_K, kSmallestLift_K);
  const double tcWork = std::max(condensing_C, evaporating_C + lift);
  return work(p, std::log(p.isentropic_best_ratio), r1234yf::saturationLogs(evaporating_C),
              r1234yf::saturationLogs(tcWork), evaporating_C, tcWork)
      .workPerKg;
}

std::string compressorParametersError(const CompressorParameters& p) {
  std::ostringstream out;
  auto require = [&out](bool ok, const char* field, double value, const char* fix) {
    if (!ok && out.tellp() == 0) out << field << " = " << value << ": " << fix;
  };
  require(p.max_power_W > 0, "max_power_W", p.max_power_W, "give the compressor's electric rating, > 0");
  require(p.displacement_cm3 > 0, "displacement_cm3", p.displacement_cm3, "give the swept volume per revolution, > 0");
  require(p.max_speed_rpm > 0, "max_speed_rpm", p.max_speed_rpm, "give the maximum shaft speed, > 0");
  require(p.volumetric_efficiency_nominal > 0 && p.volumetric_efficiency_nominal <= 1, "volumetric_efficiency_nominal",
          p.volumetric_efficiency_nominal, "use a value in (0, 1]");
  require(p.volumetric_efficiency_slope >= 0, "volumetric_efficiency_slope", p.volumetric_efficiency_slope,
          "use a value >= 0 (efficiency falls with the pressure ratio)");
  require(p.isentropic_efficiency_peak > 0 && p.isentropic_efficiency_peak <= 1, "isentropic_efficiency",
          p.isentropic_efficiency_peak, "use a value in (0, 1]; 0.6-0.7 is typical of a scroll");
  require(p.isentropic_best_ratio >= 1, "isentropic_efficiency_best_ratio", p.isentropic_best_ratio,
          "use a pressure ratio of 1 or more; 2-3 is typical of a scroll");
  require(p.isentropic_falloff >= 0, "isentropic_efficiency_falloff", p.isentropic_falloff,
          "use a value >= 0 (0 keeps the efficiency constant)");
  require(p.motor_efficiency > 0 && p.motor_efficiency <= 1, "motor_efficiency", p.motor_efficiency,
          "use a value in (0, 1]; about 0.9 for motor and inverter");
  require(p.min_evaporating_C >= r1234yf::kMinTemperature_C, "min_evaporating_C", p.min_evaporating_C,
          "the R1234yf table starts at -40 degC; use -40 or more");
  require(p.max_condensing_C <= r1234yf::kMaxTemperature_C, "max_condensing_C", p.max_condensing_C,
          "the R1234yf table ends at 80 degC; use 80 or less");
  require(p.max_condensing_C > p.min_evaporating_C, "max_condensing_C", p.max_condensing_C,
          "must lie above min_evaporating_C");
  require(p.min_lift_K >= kSmallestLift_K, "min_lift_K", p.min_lift_K, "use 0.1 K or more (5 K is typical)");
  return out.str();
}

}  // namespace tmsarch
