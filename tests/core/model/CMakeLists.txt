tmsarch_add_gtest(test_model
  SOURCES AtomicFileTest.cpp ArchitectureFileTest.cpp LenientLoadTest.cpp MetricBrushFileTest.cpp ObjectiveFileTest.cpp ModeAnalysisTest.cpp ProjectFileTest.cpp ProjectValidationTest.cpp ProjectMigrationTest.cpp SchemaVersionTest.cpp CycleNamesTest.cpp ClimatePresetsTest.cpp TuningSettingsTest.cpp ProjectTestSupport.h
  LIBS tmsarch_model)
