tmsarch_add_gtest(test_report
  SOURCES SvgChartTest.cpp SankeyChartTest.cpp StudyReportTest.cpp ExplanationReportTest.cpp FrontExplanationReportTest.cpp TuningReportTest.cpp
  LIBS tmsarch_report_core)
