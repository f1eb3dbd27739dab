add_library(tmsarch_verify STATIC
  Verifier.h Verifier.cpp
  StructureCheck.h StructureCheck.cpp
  PlantModeCheck.h PlantModeCheck.cpp
  HydraulicCheck.h HydraulicCheck.cpp
  VerifyText.h VerifyText.cpp
)
target_link_libraries(tmsarch_verify PUBLIC tmsarch_plant tmsarch_hydraulics PRIVATE tmsarch_warnings)
