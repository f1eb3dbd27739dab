tmsarch_add_gtest(test_study
  SOURCES ParetoTest.cpp ObjectiveTest.cpp StudyPipelineTest.cpp SvgChartTest.cpp ResultsFilesTest.cpp
          StudyReportTest.cpp
  LIBS tmsarch_study)

# The pipeline on the real stages (needs every stage library).
if(TARGET tmsarch_enumerate AND TARGET tmsarch_valves AND TARGET tmsarch_plant AND TARGET tmsarch_verify
   AND TARGET tmsarch_sim)
  tmsarch_add_gtest(test_study_real SOURCES RealStudyTest.cpp LIBS tmsarch_study)
endif()
