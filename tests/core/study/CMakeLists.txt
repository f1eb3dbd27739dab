tmsarch_add_gtest(test_study
  SOURCES ParetoTest.cpp ObjectiveTest.cpp StudyPipelineTest.cpp SvgChartTest.cpp ResultsFilesTest.cpp
          StudyReportTest.cpp
  LIBS tmsarch_study)
