add_library(tmsarch_valves STATIC
  ValvePlacer.h ValvePlacer.cpp
  ValveProblem.h ValveProblem.cpp
  ValveSearch.h ValveSearch.cpp
  HittingSet.h HittingSet.cpp
  MultiwayValves.h MultiwayValves.cpp
  ArchitectureComplexity.h ArchitectureComplexity.cpp
)
target_link_libraries(tmsarch_valves PUBLIC tmsarch_model PRIVATE tmsarch_warnings)
