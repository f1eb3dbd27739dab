tmsarch_add_gtest(test_report
  SOURCES PdfReportTest.cpp
  LIBS tmsarch_report)
