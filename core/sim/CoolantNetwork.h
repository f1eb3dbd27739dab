#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/hydraulics/HydraulicSolver.h"
#include "core/model/Project.h"
#include "core/plant/PlantNetwork.h"
#include "core/sim/SparsityBuilder.h"

namespace tmsarch {

// The coolant side of the thermal network (docs/method.md#thermal-network):
// one control volume per element (lines may have several cells), upwind
// transport between them at the flows of the current mode, junctions
// without volume at the flow-weighted mix of their inflows, losses of lines
// to ambient, and dead legs for stagnant elements. It owns the first
// cellCount() states of the model.
class CoolantNetwork {
 public:
  CoolantNetwork(const Project& project, const PlantNetwork& plant);

  int cellCount() const { return static_cast<int>(capacity_.size()); }
  int elementCount() const { return static_cast<int>(cellStart_.size()); }
  double cellCapacity(int cell) const { return capacity_[cell]; }
  // Lump name of a cell for the time series: the element label, with "#k"
  // for the k-th cell of a multi-cell line.
  std::string cellName(int cell) const;
  int firstCell(int e) const { return cellStart_[e]; }
  int cellsOf(int e) const { return cellCount_[e]; }
  int elementOfComponent(int component) const { return elementOfComponent_[component]; }

  void setMode(const HydraulicSolution& hydraulics);

  double flow_m3_per_s(int e) const { return flow_[e]; }
  bool flowing(int e) const { return flowing_[e]; }
  // rho cp |q| of a flowing element, 0 for a stagnant one.
  double capacityRate_W_per_K(int e) const { return flowing_[e] ? rhoCp_ * std::abs(flow_[e]) : 0.0; }
  double rhoCp() const { return rhoCp_; }

  // Junction temperatures of state y; call before inflowTemperature().
  void mixJunctions(const double* y) const;
  // Temperature of the coolant entering element e (its upstream junction),
  // or its own first cell when it is stagnant.
  double inflowTemperature(int e, const double* y) const;
  // Temperature of the coolant leaving element e (the last cell along the
  // flow; before the first mode, the last cell).
  double outletTemperature(int e, const double* y) const;

  // Transport, line losses and dead legs into heat (W per state); the heat
  // lost to ambient through the lines is returned.
  double addTransport(const double* y, double ambient_C, double* heat) const;

  // Cells whose temperature the inflow of element e depends on.
  const std::vector<int>& inflowCells(int e) const { return inflowCells_[e]; }
  void declareDependencies(SparsityBuilder& sparsity) const;

  // Test-only: drop the lines' losses to ambient from the transport while
  // still reporting them, so that the energy audit can be shown to fail.
  void dropLineLossForTest(bool drop) { dropLineLoss_ = drop; }

 private:
  struct Mixing {  // a node's temperature = sum w * T[cell]
    std::vector<std::pair<int, double>> terms;
  };
  struct DeadLeg {  // a stagnant cell exchanging with the node it hangs from
    int cell;
    int node;
    std::vector<std::pair<int, double>> compensation;  // flowing cells that supply the heat, with shares
  };

  const Project& project_;
  const PlantNetwork& plant_;
  double rhoCp_;
  std::vector<int> cellStart_, cellCount_;
  std::vector<int> elementOfComponent_;
  std::vector<double> capacity_, lossUa_;

  // Per mode.
  std::vector<double> flow_;
  std::vector<bool> flowing_;
  std::vector<int> upstreamNode_, inletCell_, outletCell_;
  std::vector<Mixing> mixing_;
  std::vector<DeadLeg> deadLegs_;
  std::vector<std::vector<int>> inflowCells_;
  bool dropLineLoss_ = false;
  mutable std::vector<double> nodeT_;
};

}  // namespace tmsarch
