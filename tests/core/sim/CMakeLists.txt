tmsarch_add_gtest(test_sim
  SOURCES DriveCycleTest.cpp ThermalModelTest.cpp SimulatorTest.cpp ModeSelectorTest.cpp
  LIBS tmsarch_sim)
