# One Google Benchmark program per area.
add_executable(sim_bench SimBench.cpp)
target_link_libraries(sim_bench PRIVATE tmsarch_sim tmsarch_hydraulics tmsarch_plant tmsarch_valves tmsarch_enumerate
                      benchmark::benchmark tmsarch_warnings)
add_executable(valves_bench ValvesBench.cpp)
target_link_libraries(valves_bench PRIVATE tmsarch_verify tmsarch_valves tmsarch_enumerate
                      benchmark::benchmark tmsarch_warnings)
add_executable(enumerate_bench EnumerateBench.cpp)
target_link_libraries(enumerate_bench PRIVATE tmsarch_enumerate benchmark::benchmark tmsarch_warnings)
add_executable(study_bench StudyBench.cpp StudyScaleBench.cpp)
target_link_libraries(study_bench PRIVATE tmsarch_report_core benchmark::benchmark tmsarch_warnings)
if(TARGET tmsarch_pdf)
  target_link_libraries(study_bench PRIVATE tmsarch_pdf)
  target_compile_definitions(study_bench PRIVATE TMSARCH_BENCH_PDF)
endif()
add_executable(heatpump_bench HeatPumpBench.cpp)
target_link_libraries(heatpump_bench PRIVATE tmsarch_sim benchmark::benchmark tmsarch_warnings)
