tmsarch_add_gtest(test_sim
  SOURCES DriveCycleTest.cpp ThermalModelTest.cpp SimulatorTest.cpp ModeSelectorTest.cpp
  LIBS tmsarch_sim)

# The full pipeline (enumerate, valves, plant, simulate) on enumerated architectures.
tmsarch_add_gtest(test_sim_end_to_end
  SOURCES EndToEndTest.cpp
  LIBS tmsarch_sim tmsarch_plant tmsarch_valves tmsarch_enumerate)
