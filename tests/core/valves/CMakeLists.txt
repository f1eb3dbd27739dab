tmsarch_add_gtest(test_valves
  SOURCES HandArchitectures.h HandArchitectures.cpp ValvePlacerTest.cpp MultiwayValvesTest.cpp HittingSetTest.cpp
  LIBS tmsarch_valves)
