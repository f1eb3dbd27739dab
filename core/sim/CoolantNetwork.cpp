#include "core/sim/CoolantNetwork.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tmsarch {
namespace {

// Flows below this are stagnant (6e-5 L/min): the hydraulic solve leaves
// ~1e-17 m3/s in dead ends.
constexpr double kStagnantFlow = 1e-9;
// Valves, pumps and zero-length connectors hold the coolant of 10 cm of bore.
constexpr double kFittingLength_m = 0.1;

}  // namespace

CoolantNetwork::CoolantNetwork(const Project& project, const PlantNetwork& plant)
    : project_(project),
      plant_(plant),
      rhoCp_(project.parameters.coolant.density_kg_per_m3 * project.parameters.coolant.cp_J_per_kgK) {
  const auto& par = project.parameters;
  const double bore = par.lines.bore_mm * 1e-3;
  const double area = std::numbers::pi * bore * bore / 4.0;
  const int lineCells = std::max(1, par.lines.cells);
  const std::size_t ne = plant.elements.size();
  cellStart_.resize(ne);
  cellCount_.resize(ne);
  elementOfComponent_.assign(project.components.size(), -1);
  int cells = 0;
  for (std::size_t e = 0; e < ne; ++e) {
    const auto& el = plant.elements[e];
    const int n = el.kind == ElementKind::Line ? lineCells : 1;
    cellStart_[e] = cells;
    cellCount_[e] = n;
    cells += n;
    double volume = area * kFittingLength_m;
    double loss = 0;
    switch (el.kind) {
      case ElementKind::Component:
        volume = project.components.at(el.component).param("coolant_volume_L") * 1e-3;
        elementOfComponent_[el.component] = static_cast<int>(e);
        break;
      case ElementKind::Line:
        volume = area * std::max(el.length_m, kFittingLength_m);
        loss = par.lines.loss_ua_W_per_K;
        break;
      case ElementKind::Connector: volume = area * std::max(el.length_m, kFittingLength_m); break;
      case ElementKind::Valve:
      case ElementKind::Pump: break;
    }
    for (int k = 0; k < n; ++k) {
      capacity_.push_back(rhoCp_ * volume / n);
      lossUa_.push_back(loss / n);
    }
  }
  nodeT_.assign(plant.nodes.size(), 0.0);
  mixing_.assign(plant.nodes.size(), {});
  flow_.assign(ne, 0.0);
  flowing_.assign(ne, false);
  upstreamNode_.assign(ne, -1);
  inletCell_.assign(ne, -1);
  outletCell_.assign(ne, -1);
  inflowCells_.assign(ne, {});
}

std::string CoolantNetwork::cellName(int cell) const {
  const auto it = std::upper_bound(cellStart_.begin(), cellStart_.end(), cell);
  const int e = static_cast<int>(it - cellStart_.begin()) - 1;
  // append() rather than operator+: GCC 12 reports a false -Wrestrict for
  // "literal" + std::to_string().
  std::string name = plant_.elements[e].label;
  if (name.empty()) name.append("E").append(std::to_string(e));
  if (cellCount_[e] > 1) name.append("#").append(std::to_string(cell - cellStart_[e]));
  return name;
}

void CoolantNetwork::setMode(const HydraulicSolution& hydraulics) {
  const std::size_t ne = plant_.elements.size(), nn = plant_.nodes.size();
  std::vector<double> inflow(nn, 0.0), outflow(nn, 0.0);
  for (std::size_t e = 0; e < ne; ++e) {
    const auto& el = plant_.elements[e];
    const double q = hydraulics.flow_m3_per_s.at(e);
    flow_[e] = q;
    flowing_[e] = std::abs(q) > kStagnantFlow;
    const int first = cellStart_[e], last = cellStart_[e] + cellCount_[e] - 1;
    if (flowing_[e]) {
      upstreamNode_[e] = q > 0 ? el.from : el.to;
      inletCell_[e] = q > 0 ? first : last;
      outletCell_[e] = q > 0 ? last : first;
      outflow[upstreamNode_[e]] += std::abs(q);
      inflow[q > 0 ? el.to : el.from] += std::abs(q);
    } else {
      upstreamNode_[e] = -1;
      inletCell_[e] = first;
      outletCell_[e] = last;
    }
  }
  mixing_.assign(nn, {});
  std::vector<int> stagnantDegree(nn, 0);
  for (std::size_t e = 0; e < ne; ++e) {
    const auto& el = plant_.elements[e];
    const int first = cellStart_[e], last = cellStart_[e] + cellCount_[e] - 1;
    if (flowing_[e]) {
      const int down = flow_[e] > 0 ? el.to : el.from;
      mixing_[down].terms.emplace_back(outletCell_[e], std::abs(flow_[e]) / inflow[down]);
    } else {
      for (auto [node, cell] : {std::pair{el.from, first}, std::pair{el.to, last}}) {
        if (inflow[node] > 0) continue;
        mixing_[node].terms.emplace_back(cell, 1.0);
        ++stagnantDegree[node];
      }
    }
  }
  // A node no flow enters sits at the mean of the stagnant elements meeting there.
  for (std::size_t n = 0; n < nn; ++n)
    if (inflow[n] <= 0)
      for (auto& term : mixing_[n].terms) term.second = 1.0 / stagnantDegree[n];

  deadLegs_.clear();
  for (std::size_t e = 0; e < ne; ++e) {
    if (flowing_[e]) continue;
    const auto& el = plant_.elements[e];
    const int first = cellStart_[e], last = cellStart_[e] + cellCount_[e] - 1;
    for (auto [node, cell] : {std::pair{el.from, first}, std::pair{el.to, last}}) {
      DeadLeg leg{cell, node, {}};
      // At a flowing node the dead leg's heat comes from the coolant
      // leaving the node, in proportion to its flow, so energy is conserved.
      if (inflow[node] > 0)
        for (std::size_t f = 0; f < ne; ++f)
          if (flowing_[f] && upstreamNode_[f] == node)
            leg.compensation.emplace_back(inletCell_[f], std::abs(flow_[f]) / outflow[node]);
      deadLegs_.push_back(std::move(leg));
    }
  }
  for (std::size_t e = 0; e < ne; ++e) {
    inflowCells_[e].clear();
    if (flowing_[e])
      for (const auto& [cell, w] : mixing_[upstreamNode_[e]].terms) inflowCells_[e].push_back(cell);
    else
      inflowCells_[e].push_back(cellStart_[e]);
  }
}

void CoolantNetwork::mixJunctions(const double* y) const {
  for (std::size_t n = 0; n < nodeT_.size(); ++n) {
    double s = 0;
    for (const auto& [cell, w] : mixing_[n].terms) s += w * y[cell];
    nodeT_[n] = s;
  }
}

double CoolantNetwork::inflowTemperature(int e, const double* y) const {
  return flowing_[e] ? nodeT_[upstreamNode_[e]] : y[cellStart_[e]];
}

double CoolantNetwork::outletTemperature(int e, const double* y) const {
  const int cell = outletCell_[e] >= 0 ? outletCell_[e] : cellStart_[e] + cellCount_[e] - 1;
  return y[cell];
}

double CoolantNetwork::addTransport(const double* y, double ambient_C, double* heat) const {
  double toAmbient = 0;
  for (std::size_t e = 0; e < cellStart_.size(); ++e) {
    const int first = cellStart_[e], count = cellCount_[e];
    if (flowing_[e]) {
      const double c = rhoCp_ * std::abs(flow_[e]);
      const int step = flow_[e] > 0 ? 1 : -1;
      int cell = inletCell_[e];
      double upstream = nodeT_[upstreamNode_[e]];
      for (int k = 0; k < count; ++k, cell += step) {
        heat[cell] += c * (upstream - y[cell]);
        upstream = y[cell];
      }
    }
    for (int k = 0; k < count; ++k) {
      const int cell = first + k;
      if (lossUa_[cell] == 0) continue;
      const double h = lossUa_[cell] * (ambient_C - y[cell]);
      if (!dropLineLoss_) heat[cell] += h;
      toAmbient -= h;
    }
  }
  const double g = project_.parameters.losses.dead_leg_W_per_K;
  for (const DeadLeg& leg : deadLegs_) {
    const double h = g * (nodeT_[leg.node] - y[leg.cell]);
    heat[leg.cell] += h;
    for (const auto& [cell, share] : leg.compensation) heat[cell] -= h * share;
  }
  return toAmbient;
}

void CoolantNetwork::declareDependencies(SparsityBuilder& sparsity) const {
  for (std::size_t e = 0; e < cellStart_.size(); ++e) {
    const int first = cellStart_[e], count = cellCount_[e];
    for (int k = 0; k < count; ++k) sparsity.add(first + k, first + k);
    if (!flowing_[e]) continue;
    const int step = flow_[e] > 0 ? 1 : -1;
    int cell = inletCell_[e];
    for (int k = 0; k < count; ++k, cell += step) {
      if (k == 0)
        for (int c : inflowCells_[e]) sparsity.add(cell, c);
      else
        sparsity.add(cell, cell - step);
    }
  }
  for (const DeadLeg& leg : deadLegs_) {
    for (const auto& [cell, w] : mixing_[leg.node].terms) sparsity.add(leg.cell, cell);
    for (const auto& [cell, share] : leg.compensation) {
      sparsity.add(cell, leg.cell);
      for (const auto& [mixed, w] : mixing_[leg.node].terms) sparsity.add(cell, mixed);
    }
  }
}

}  // namespace tmsarch
