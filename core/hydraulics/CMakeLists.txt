add_library(tmsarch_hydraulics STATIC
  HydraulicSolver.h HydraulicSolver.cpp
  ElementLaw.h ElementLaw.cpp
)
target_include_directories(tmsarch_hydraulics PUBLIC "${PROJECT_SOURCE_DIR}/core")
target_link_libraries(tmsarch_hydraulics PUBLIC tmsarch_model PRIVATE Eigen3::Eigen tmsarch_warnings)
