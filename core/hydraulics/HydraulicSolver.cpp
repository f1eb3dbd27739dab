#include "core/hydraulics/HydraulicSolver.h"

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <cmath>
#include <numeric>
#include <sstream>

#include "core/hydraulics/ElementLaw.h"

namespace tmsarch {
namespace {

constexpr int kMaxIterations = 200;
// Parts with more unknown pressures than this use the sparse factorization.
// Measured per Newton step on ring-with-chords Laplacians: below ~60
// unknowns dense and sparse LDLT are within noise of each other (~1-90 us);
// at 100 dense takes ~1-2 ms and sparse ~10 us, at 400 ~60 ms against
// ~0.3 ms. Ordinary parts stay dense, so their results are unchanged.
constexpr int kDenseUnknowns = 100;
constexpr int kMaxHalvings = 40;
// Mass balance tolerance: 1e-14 m3/s is 6e-10 L/min, still well above
// round-off for flows of ~1e-3 m3/s; Newton converges quadratically, so the
// last iterations are cheap. The thermal energy balance relies on it.
constexpr double kFlowTolerance = 1e-14;
// When the line search cannot improve further, a mass imbalance below this is
// round-off, not failure.
constexpr double kAcceptableImbalance = 1e-11;

int findRoot(std::vector<int>& parent, int n) {
  while (parent[n] != n) n = parent[n] = parent[parent[n]];
  return n;
}

// One connected part with at least one active pump.
struct Part {
  std::vector<int> nodes;     // plant node ids; nodes[0] is the reference
  std::vector<int> elements;  // open elements inside the part
};

class PartSolver {
 public:
  PartSolver(const PlantNetwork& plant, const Part& part, const std::vector<ElementLaw>& laws)
      : plant_(plant), part_(part), laws_(laws), local_(plant.nodes.size(), -1) {
    for (std::size_t i = 0; i < part.nodes.size(); ++i) local_[part.nodes[i]] = static_cast<int>(i);
  }

  // Returns false with a reason when Newton did not converge.
  bool solve(std::vector<double>& pressure, std::vector<double>& flow, int* iterations, std::string* error) {
    const int n = static_cast<int>(part_.nodes.size()) - 1;  // unknowns: all but the reference
    Eigen::VectorXd p = Eigen::VectorXd::Zero(n + 1);
    Eigen::VectorXd residual(n + 1);
    double norm = evaluate(p, flow, residual);
    for (int it = 0; it < kMaxIterations; ++it) {
      if (residual.tail(n).lpNorm<Eigen::Infinity>() < kFlowTolerance) {
        *iterations += it;
        for (int i = 0; i <= n; ++i) pressure[part_.nodes[i]] = p[i];
        return true;
      }
      Eigen::VectorXd step = Eigen::VectorXd::Zero(n + 1);
      if (!newtonStep(flow, residual, n, step)) break;
      double alpha = 1.0;
      Eigen::VectorXd trial(n + 1), trialResidual(n + 1);
      std::vector<double> trialFlow = flow;
      bool accepted = false;
      for (int h = 0; h < kMaxHalvings; ++h, alpha *= 0.5) {
        trial = p + alpha * step;
        const double trialNorm = evaluate(trial, trialFlow, trialResidual);
        if (trialNorm < (1.0 - 1e-4 * alpha) * norm || trialNorm < kFlowTolerance) {
          p = trial;
          flow = trialFlow;
          residual = trialResidual;
          norm = trialNorm;
          accepted = true;
          break;
        }
      }
      if (!accepted) {
        *iterations += it;
        if (norm < kAcceptableImbalance) {
          for (int i = 0; i <= n; ++i) pressure[part_.nodes[i]] = p[i];
          return true;
        }
        std::ostringstream msg;
        msg << "hydraulic Newton stalled (line search failed) with a mass imbalance of " << norm << " m3/s";
        *error = msg.str();
        return false;
      }
    }
    std::ostringstream msg;
    msg << "hydraulic Newton did not converge in " << kMaxIterations << " iterations (mass imbalance "
        << residual.tail(n).lpNorm<Eigen::Infinity>() << " m3/s)";
    *error = msg.str();
    *iterations += kMaxIterations;
    return false;
  }

 private:
  // The Newton step J dp = -r over the unknown pressures, J the weighted
  // Laplacian of the part (docs/method.md#hydraulics). Dense LDLT for the
  // parts of ordinary architectures, where it is fastest; sparse LDLT
  // beyond kDenseUnknowns, where a dense matrix would grow with the square of
  // the part (docs/method.md#faults). False when the factorization fails.
  bool newtonStep(const std::vector<double>& flow, const Eigen::VectorXd& residual, int n, Eigen::VectorXd& step) {
    if (n <= kDenseUnknowns) {
      Eigen::MatrixXd jac = Eigen::MatrixXd::Zero(n + 1, n + 1);
      for (int e : part_.elements) {
        const double g = laws_[e].conductanceAt(flow[e]);
        const int a = local_[plant_.elements[e].from], b = local_[plant_.elements[e].to];
        jac(a, a) += g;
        jac(b, b) += g;
        jac(a, b) -= g;
        jac(b, a) -= g;
      }
      Eigen::LDLT<Eigen::MatrixXd> ldlt(jac.bottomRightCorner(n, n));
      if (ldlt.info() != Eigen::Success) return false;
      step.tail(n) = ldlt.solve(-residual.tail(n));
      return true;
    }
    // Unknown k is local node k + 1 (local node 0 is the reference).
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(4 * part_.elements.size());
    for (int e : part_.elements) {
      const double g = laws_[e].conductanceAt(flow[e]);
      const int a = local_[plant_.elements[e].from] - 1, b = local_[plant_.elements[e].to] - 1;
      if (a >= 0) entries.emplace_back(a, a, g);
      if (b >= 0) entries.emplace_back(b, b, g);
      if (a >= 0 && b >= 0) {
        entries.emplace_back(a, b, -g);
        entries.emplace_back(b, a, -g);
      }
    }
    Eigen::SparseMatrix<double> jac(n, n);
    jac.setFromTriplets(entries.begin(), entries.end());
    // The pattern is the part's, the same every iteration: analyse it once.
    if (!sparseAnalysed_) {
      sparse_.analyzePattern(jac);
      sparseAnalysed_ = true;
    }
    sparse_.factorize(jac);
    if (sparse_.info() != Eigen::Success) return false;
    step.tail(n) = sparse_.solve(-residual.tail(n));
    return sparse_.info() == Eigen::Success;
  }

  // Flows for the pressures p, net outflow per local node; returns the
  // 2-norm of the outflows of the unknown nodes.
  double evaluate(const Eigen::VectorXd& p, std::vector<double>& flow, Eigen::VectorXd& residual) const {
    residual.setZero();
    for (int e : part_.elements) {
      const auto& el = plant_.elements[e];
      const int a = local_[el.from], b = local_[el.to];
      const double q = laws_[e].flowFor(p[a] - p[b] + laws_[e].head);
      flow[e] = q;
      residual[a] += q;
      residual[b] -= q;
    }
    const int n = static_cast<int>(residual.size()) - 1;
    return residual.tail(n).norm();
  }

  const PlantNetwork& plant_;
  const Part& part_;
  const std::vector<ElementLaw>& laws_;
  std::vector<int> local_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> sparse_;
  bool sparseAnalysed_ = false;
};

}  // namespace

HydraulicSolution solveHydraulics(const Project& project, const PlantNetwork& plant, int modeIndex) {
  HydraulicSolution sol;
  const std::size_t nodeCount = plant.nodes.size(), elementCount = plant.elements.size();
  sol.flow_m3_per_s.assign(elementCount, 0.0);
  sol.pressure_Pa.assign(nodeCount, 0.0);
  sol.pumpPower_W.assign(elementCount, 0.0);
  if (modeIndex < 0 || modeIndex >= static_cast<int>(plant.modes.size())) {
    sol.error = "the plant has no mode with index " + std::to_string(modeIndex);
    return sol;
  }
  const PlantMode& mode = plant.modes[modeIndex];
  auto isOpen = [&](std::size_t e) { return mode.open.empty() || mode.open.at(e); };
  std::vector<bool> active(elementCount, false);
  std::vector<double> headFraction(elementCount, 1.0);
  for (std::size_t i = 0; i < mode.activePumps.size(); ++i) {
    const int e = mode.activePumps[i];
    if (e < 0 || e >= static_cast<int>(elementCount) || plant.elements[e].kind != ElementKind::Pump) {
      sol.error = "mode " + std::to_string(mode.mode) + ": active pump " + std::to_string(e) + " is not a pump element";
      return sol;
    }
    active[e] = true;
    if (i < mode.pumpHeadFraction.size()) headFraction[e] = mode.pumpHeadFraction[i];
  }

  std::vector<ElementLaw> laws(elementCount);
  for (std::size_t e = 0; e < elementCount; ++e) {
    const auto& el = plant.elements[e];
    if (el.from < 0 || el.to < 0 || el.from >= static_cast<int>(nodeCount) || el.to >= static_cast<int>(nodeCount)) {
      sol.error = "element " + el.label + " has an invalid node";
      return sol;
    }
    if (el.kind == ElementKind::Pump && !project.components.at(el.component).pump) {
      sol.error = "pump element " + el.label + " belongs to a component without a pump";
      return sol;
    }
    laws[e] = elementLaw(project, el, active[e], headFraction[e]);
    if (!std::isfinite(laws[e].K) || !std::isfinite(laws[e].R) || laws[e].K < 0 || laws[e].R <= 0) {
      sol.error = "element " + el.label + " has a non-physical loss (check its pressure-drop parameters)";
      return sol;
    }
  }

  std::vector<int> parent(nodeCount);
  std::iota(parent.begin(), parent.end(), 0);
  for (std::size_t e = 0; e < elementCount; ++e)
    if (isOpen(e)) parent[findRoot(parent, plant.elements[e].from)] = findRoot(parent, plant.elements[e].to);

  std::vector<int> partOfRoot(nodeCount, -1);
  std::vector<Part> parts;
  sol.partOfNode.assign(nodeCount, -1);
  for (std::size_t v = 0; v < nodeCount; ++v) {
    const int r = findRoot(parent, static_cast<int>(v));
    if (partOfRoot[r] < 0) {
      partOfRoot[r] = static_cast<int>(parts.size());
      parts.emplace_back();
    }
    sol.partOfNode[v] = partOfRoot[r];
    parts[partOfRoot[r]].nodes.push_back(static_cast<int>(v));
  }
  sol.partDriven.assign(parts.size(), false);
  for (std::size_t e = 0; e < elementCount; ++e) {
    if (!isOpen(e)) continue;
    const int part = sol.partOfNode[plant.elements[e].from];
    parts[part].elements.push_back(static_cast<int>(e));
    if (active[e]) sol.partDriven[part] = true;
  }

  for (std::size_t k = 0; k < parts.size(); ++k) {
    if (!sol.partDriven[k]) continue;
    PartSolver solver(plant, parts[k], laws);
    if (!solver.solve(sol.pressure_Pa, sol.flow_m3_per_s, &sol.iterations, &sol.error)) {
      sol.error = "mode " + std::to_string(mode.mode) + ": " + sol.error;
      return sol;
    }
  }
  for (std::size_t e = 0; e < elementCount; ++e) {
    if (!active[e] || !isOpen(e)) continue;
    const double q = sol.flow_m3_per_s[e];
    const double head = laws[e].pumpHead(q);
    const double efficiency = project.components[plant.elements[e].component].pump->efficiency;
    sol.pumpPower_W[e] = head * q > 0 ? head * q / efficiency : 0.0;
  }
  sol.converged = true;
  return sol;
}

}  // namespace tmsarch
