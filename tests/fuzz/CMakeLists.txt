# libFuzzer targets (clang only): cmake -DTMSARCH_BUILD_FUZZERS=ON with
# CC=clang CXX=clang++; see docs/fuzzing.md.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "TMSARCH_BUILD_FUZZERS needs clang (libFuzzer); the fuzz targets are skipped")
  return()
endif()

# -Wshadow=local in the project warnings is GCC-only.
set(TMSARCH_FUZZ_FLAGS -Wno-unknown-warning-option -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)

# The code under test carries coverage instrumentation and the sanitizers;
# whatever links it (the unit tests of this build too) gets the sanitizer
# runtimes.
target_compile_options(tmsarch_model PRIVATE -fsanitize=fuzzer-no-link ${TMSARCH_FUZZ_FLAGS})
target_link_options(tmsarch_model INTERFACE -fsanitize=address,undefined)

add_executable(fuzz_project_loader ProjectLoaderFuzzer.cpp)
target_compile_options(fuzz_project_loader PRIVATE -fsanitize=fuzzer ${TMSARCH_FUZZ_FLAGS})
target_link_options(fuzz_project_loader PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(fuzz_project_loader PRIVATE tmsarch_model tmsarch_warnings)

# A short smoke run over the seed corpus so that a fuzz build's ctest proves
# the target starts and the known inputs (including past crashes) pass.
add_test(NAME fuzz_project_loader_corpus
         COMMAND fuzz_project_loader -runs=0 "${CMAKE_CURRENT_SOURCE_DIR}/corpus/project")
