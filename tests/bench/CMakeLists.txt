# One Google Benchmark program per area; each block only builds when its
# source exists, so areas add theirs without touching the others.
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/SimBench.cpp")
  add_executable(sim_bench SimBench.cpp)
  target_link_libraries(sim_bench PRIVATE tmsarch_sim tmsarch_plant tmsarch_valves tmsarch_enumerate
                        benchmark::benchmark tmsarch_warnings)
endif()
