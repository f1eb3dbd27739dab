# tmsarch_report_core: the study report as a document (ReportDocument), its
# charts as SVG and the HTML writer; pure C++, after the study in the
# pipeline. The Qt PDF renderer of the same document is ui/pdf (tmsarch_pdf).
add_library(tmsarch_report_core STATIC
  SvgChart.h SvgChart.cpp
  SankeyChart.h SankeyChart.cpp
  ReportDocument.h ReportDocument.cpp
  HtmlReport.h HtmlReport.cpp
  StudyCharts.h StudyCharts.cpp
  StudyReport.h StudyReport.cpp
  ExplanationReport.h ExplanationReport.cpp
  RobustFrontReport.h RobustFrontReport.cpp
  TuningReport.h TuningReport.cpp
  FrontExplanationReport.h FrontExplanationReport.cpp
  CoverageTables.h CoverageTables.cpp
  ArchitectureDrawing.h ArchitectureDrawing.cpp
  FixedDecimals.h
)
target_link_libraries(tmsarch_report_core PUBLIC tmsarch_study PRIVATE tmsarch_warnings)
