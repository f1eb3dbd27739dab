#include <gtest/gtest.h>

#include "core/sim/EnergyAudit.h"

namespace tmsarch {
namespace {

// Two lumps (100 and 50 J/K) and one boundary channel; hand-worked numbers.
TimeSeries handSeries(double heatIn_W) {
  TimeSeries s;
  s.columns = {{Signal::Time, "", "time_s"},
               {Signal::LumpTemperature, "a", "T_a_C", 100.0},
               {Signal::LumpTemperature, "b", "T_b_C", 50.0},
               {Signal::BoundaryHeat, "heater", "Q_in_heater_W"}};
  // Rows hold interval means: heatIn_W over 0..1 s, 10 W over 1..2 s.
  s.rows = {{0, 0.0, 0.0, 0.0}, {1, 0.3, 0.0, heatIn_W}, {2, 0.5, 0.2, 10.0}};
  return s;
}

TEST(EnergyAudit, BalancesStoredEnergyAgainstIntegratedBoundaryFlows) {
  // Stored: 100 J/K x 0.5 K + 50 J/K x 0.2 K = 60 J; boundary: 50 W x 1 s + 10 W x 1 s = 60 J.
  const EnergyAudit a = auditEnergy(handSeries(50.0));
  EXPECT_TRUE(a.complete);
  EXPECT_DOUBLE_EQ(a.storedChange_J, 60.0);
  EXPECT_DOUBLE_EQ(a.boundary_J, 60.0);
  EXPECT_DOUBLE_EQ(a.moved_J, 60.0);
  EXPECT_DOUBLE_EQ(a.residual(), 0.0);
}

TEST(EnergyAudit, AMissingFlowShowsAsTheResidual) {
  // 20 W instead of 50 W in the first second: 30 J unaccounted of 60 J stored.
  const EnergyAudit a = auditEnergy(handSeries(20.0));
  EXPECT_DOUBLE_EQ(a.boundary_J, 30.0);
  EXPECT_DOUBLE_EQ(a.residual(), 0.5);
}

TEST(EnergyAudit, NormalisesByTheEnergyMovedWhenItIsLarger) {
  TimeSeries s = handSeries(50.0);
  s.columns.push_back({Signal::BoundaryHeat, "loss", "Q_in_loss_W"});
  s.rows[0].push_back(0.0);
  s.rows[1].push_back(-1000.0);
  s.rows[2].push_back(1000.0);  // moves 2000 J, nets to zero
  const EnergyAudit a = auditEnergy(s);
  EXPECT_DOUBLE_EQ(a.moved_J, 2060.0);
  EXPECT_DOUBLE_EQ(a.residual(), 0.0);
}

TEST(EnergyAudit, ASeriesWithoutLumpsIsIncomplete) {
  TimeSeries s;
  s.columns = {{Signal::Time, "", "time_s"}, {Signal::CabinAir, "", "T_cabin_C"}};
  s.rows = {{0, 0}, {1, 1}};
  EXPECT_FALSE(auditEnergy(s).complete);
}

}  // namespace
}  // namespace tmsarch
