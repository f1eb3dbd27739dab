# tmsarch_report: the study report as PDF, laid out with Qt (no widgets), so
# both the GUI and the command line can write it.
add_library(tmsarch_report STATIC
  PdfReport.h PdfReport.cpp
  PdfLayout.h PdfLayout.cpp
  GuiApplication.h GuiApplication.cpp
)
target_include_directories(tmsarch_report PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(tmsarch_report PUBLIC tmsarch_study Qt6::Gui Qt6::Svg PRIVATE tmsarch_warnings)
