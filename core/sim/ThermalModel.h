#pragma once

#include <vector>

#include "hydraulics/HydraulicSolver.h"
#include "model/Project.h"
#include "plant/PlantNetwork.h"
#include "sim/DriveCycle.h"

namespace tmsarch {

// What the scenario driver reads back from a state.
struct ThermalOutputs {
  double speed_kmh = 0;
  double cabin_C = 0;     // cabin air
  double interior_C = 0;  // seats, trim, glass
  double battery_C = 0;   // capacity-weighted over the packs
  double drivetrainMax_C = 0;
  double condenserOutlet_C = 0;  // coolant leaving the LCC (charging control)
  double compressor_W = 0;
  double cop = 0;            // heating COP of the cycle at this state (0 when off)
  double condenser_W = 0;    // Q_LCC into coolant
  double chiller_W = 0;      // Q_CHL out of coolant
  double batteryHeat_W = 0;  // I^2 R
};

// The lumped thermal network of SPEC 7.2 and the devices of 7.3 for one
// plant: one temperature state per element cell, then the device masses.
// Flows are fixed per mode (setMode); the compressor duty per control
// sample. Temperatures are in degC; device laws use kelvin where physics
// needs it (COP, battery resistance).
class ThermalModel {
 public:
  // Quadratures integrated alongside the states: net heat crossing the
  // system boundary, the sum of the magnitudes of every boundary term (the
  // "energy moved"), Q_LCC and Q_CHL.
  enum Quadrature { kNetBoundary, kMoved, kCondenser, kChiller, kQuadratureCount };

  ThermalModel(const Project& project, const PlantNetwork& plant, const Scenario& scenario, const DriveCycle& cycle);

  int stateCount() const { return stateCount_; }
  // Coolant at the temperature of the component it is in, lines and other
  // pieces at ambient, devices at the scenario's initial temperatures.
  std::vector<double> initialState() const;

  void setMode(int plantModeIndex, const HydraulicSolution& hydraulics);
  void setCompressorDuty(double duty) { duty_ = duty; }
  bool compressorAvailable() const { return compressorAvailable_; }
  double pumpPower_W() const { return pumpPower_; }
  double fanPower_W() const { return fanPower_; }
  double heaterPower_W() const { return heaterPower_; }

  // dy/dt; quad (may be null) receives the quadrature integrands.
  void rhs(double t, const double* y, double* ydot, double* quad) const;
  ThermalOutputs outputs(double t, const double* y) const;
  double storedEnergy_J(const double* y) const;
  // Outlet-cell temperature of element e (the element's single temperature
  // when it has one cell).
  double elementTemperature(const double* y, int e) const;
  double flow_m3_per_s(int e) const { return flow_[e]; }
  const std::vector<double>& capacities() const { return capacity_; }

 private:
  // Component parameters the right-hand side needs, read once: the
  // component's map lookups would dominate the evaluation otherwise. Named
  // as in ComponentKinds; zero where the kind has no such parameter.
  struct DeviceParameters {
    double capacityShare = 1;  // battery: share of the pack capacity
    double voltage_V = 0;
    double r25_mOhm = 0;
    double beta_K = 0;
    double plate_ua_W_per_K = 0;
    double motor_ua_W_per_K = 0;
    double controller_ua_W_per_K = 0;
    double motor_loss_share = 0;
    double controller_loss_share = 0;
    double blower_kg_per_s = 0;
    double fresh_air_share = 0;
    double hx_ua_W_per_K = 0;
    double envelope_ua_W_per_K = 0;
    double envelope_ua_per_kmh = 0;
    double occupant_W = 0;
    double ua_120kmh_W_per_K = 0;
    double ua_standstill_W_per_K = 0;
    double power_W = 0;
    double heat_W = 0;
    double ua_W_per_K = 0;
  };
  struct Device {
    ComponentKind kind;
    int component;
    int element;  // the coolant element it exchanges with (-1: not in the plant)
    int state;    // first device state, -1 when it has none
    DeviceParameters p;
  };
  struct Mixing {  // a node's temperature = sum w * T[cell]
    std::vector<std::pair<int, double>> terms;
  };
  struct DeadLeg {  // a stagnant cell exchanging with the node it hangs from
    int cell;
    int node;
    std::vector<std::pair<int, double>> compensation;  // flowing cells that supply the heat, with shares
  };

  static DeviceParameters readParameters(const Component& component);
  double inflowTemperature(int element, const double* y, const std::vector<double>& nodeT) const;
  // Junction temperatures (flow-weighted mix of their inflows) into nodeT_,
  // and heat_ cleared: the common start of rhs() and outputs().
  void mixJunctions(const double* y) const;
  void devices(double t, const double* y, const std::vector<double>& nodeT, double* heat, double* quad,
               ThermalOutputs* out) const;

  const Project& project_;
  const PlantNetwork& plant_;
  const Scenario& scenario_;
  const DriveCycle& cycle_;
  double rhoCp_;

  int stateCount_ = 0;
  std::vector<int> cellStart_, cellCount_;  // per element
  std::vector<double> capacity_;            // J/K per state
  std::vector<double> lossUa_;              // per cell, to ambient
  std::vector<Device> devices_;
  double totalBatteryCapacity_ = 0;
  int drivetrains_ = 0;

  // Per mode.
  std::vector<double> flow_;       // per element, signed
  std::vector<bool> flowing_;      // per element
  std::vector<int> upstreamNode_;  // per element (flowing only)
  std::vector<int> inletCell_, outletCell_;
  std::vector<Mixing> mixing_;  // per node
  std::vector<DeadLeg> deadLegs_;
  std::vector<bool> inActiveGroup_;  // per component
  bool compressorAvailable_ = false;
  bool cabinOn_ = true;
  bool driving_ = true;
  double pumpPower_ = 0, fanPower_ = 0, heaterPower_ = 0;
  double duty_ = 0;
  mutable std::vector<double> nodeT_, heat_;
};

}  // namespace tmsarch
