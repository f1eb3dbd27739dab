# tmsarch_pdf: the study report as PDF, laid out with Qt (no widgets), so
# both the GUI and the command line can write it.
add_library(tmsarch_pdf STATIC
  PdfReport.h PdfReport.cpp
  PdfLayout.h PdfLayout.cpp
  PdfFigure.h PdfFigure.cpp
  GuiApplication.h GuiApplication.cpp
)
target_include_directories(tmsarch_pdf PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(tmsarch_pdf PUBLIC tmsarch_report_core Qt6::Gui Qt6::Svg PRIVATE tmsarch_warnings)
