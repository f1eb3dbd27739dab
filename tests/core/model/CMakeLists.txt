tmsarch_add_gtest(test_model
  SOURCES ModeAnalysisTest.cpp ProjectFileTest.cpp
  LIBS tmsarch_model)
