tmsarch_add_gtest(test_pdf
  SOURCES PdfReportTest.cpp
  LIBS tmsarch_pdf)
