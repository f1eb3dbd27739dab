# One Google Benchmark program per area; each block only builds when its
# source exists, so areas add theirs without touching the others.
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/SimBench.cpp")
  add_executable(sim_bench SimBench.cpp)
  target_link_libraries(sim_bench PRIVATE tmsarch_sim tmsarch_hydraulics tmsarch_plant tmsarch_valves tmsarch_enumerate
                        benchmark::benchmark tmsarch_warnings)
endif()
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/ValvesBench.cpp")
  add_executable(valves_bench ValvesBench.cpp)
  target_link_libraries(valves_bench PRIVATE tmsarch_verify tmsarch_valves tmsarch_enumerate
                        benchmark::benchmark tmsarch_warnings)
endif()
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/EnumerateBench.cpp")
  add_executable(enumerate_bench EnumerateBench.cpp)
  target_link_libraries(enumerate_bench PRIVATE tmsarch_enumerate benchmark::benchmark tmsarch_warnings)
endif()
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/StudyBench.cpp")
  add_executable(study_bench StudyBench.cpp)
  target_link_libraries(study_bench PRIVATE tmsarch_study benchmark::benchmark tmsarch_warnings)
  if(TARGET tmsarch_report)
    target_link_libraries(study_bench PRIVATE tmsarch_report)
    target_compile_definitions(study_bench PRIVATE TMSARCH_BENCH_PDF)
  endif()
endif()
