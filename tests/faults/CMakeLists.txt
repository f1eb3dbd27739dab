# Fault injection (docs/method.md#faults): the real tmsarch-cli as a child
# process, killed with SIGKILL at random points of its write phase,
# interrupted in each phase, run twice on one folder, on a read-only folder
# as an unprivileged user, on a full file system and on hostile inputs. Run
# them alone with `ctest -L faults`.
add_executable(test_faults
  ChildProcess.h ChildProcess.cpp
  StudyFolderFaultTest.cpp
  OutputFolderFaultTest.cpp
  HostileInputFaultTest.cpp
  EnumerateFaultTest.cpp
  ResumeFaultTest.cpp)
target_link_libraries(test_faults PRIVATE nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main
                      tmsarch_warnings)
target_compile_definitions(test_faults PRIVATE
  TMSARCH_CLI_PATH="$<TARGET_FILE:tmsarch-cli>"
  TMSARCH_FAULTS_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
# Links no project library, so it names the include root itself.
target_include_directories(test_faults PRIVATE "${PROJECT_SOURCE_DIR}")
add_dependencies(test_faults tmsarch-cli)
gtest_discover_tests(test_faults DISCOVERY_TIMEOUT 60 PROPERTIES LABELS faults TIMEOUT 120)
