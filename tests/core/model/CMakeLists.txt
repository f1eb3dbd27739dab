tmsarch_add_gtest(test_model
  SOURCES ModeAnalysisTest.cpp ProjectFileTest.cpp ProjectValidationTest.cpp ProjectTestSupport.h
  LIBS tmsarch_model)
