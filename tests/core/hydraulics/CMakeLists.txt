tmsarch_add_gtest(test_hydraulics
  SOURCES HydraulicSolverTest.cpp
  LIBS tmsarch_hydraulics)
