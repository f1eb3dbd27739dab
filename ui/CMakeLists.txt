# tmsarch_ui: the Qt desktop application as a library, so that the Qt Test
# programs drive the very widgets the executable shows.
file(GLOB_RECURSE TMSARCH_UI_SOURCES CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp" "${CMAKE_CURRENT_SOURCE_DIR}/*.h")
list(FILTER TMSARCH_UI_SOURCES EXCLUDE REGEX "/ui/pdf/")

add_library(tmsarch_ui STATIC ${TMSARCH_UI_SOURCES})
set_target_properties(tmsarch_ui PROPERTIES AUTOMOC ON)
target_include_directories(tmsarch_ui PUBLIC "${PROJECT_SOURCE_DIR}")
target_compile_definitions(tmsarch_ui PRIVATE TMSARCH_VERSION="${PROJECT_VERSION}")
target_link_libraries(tmsarch_ui
  PUBLIC tmsarch_core Qt6::Widgets Qt6::Svg Qt6::PrintSupport QCustomPlotQt6::QCustomPlotQt6
  PRIVATE tmsarch_warnings)

# The Qt PDF renderer of the study report lives in pdf/.
add_subdirectory(pdf)
target_link_libraries(tmsarch_ui PUBLIC tmsarch_pdf)
