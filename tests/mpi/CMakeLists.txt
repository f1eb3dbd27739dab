# tmsarch-mpi against tmsarch-cli study: P = 1, 2 and 3 ranks write the
# files of a single-process run, results.json byte for byte (plain, screened,
# and with the robust front). Skipped (exit
# 77) when mpirun is not installed. Run alone with `ctest -L mpi`.
if(TARGET tmsarch-mpi AND TARGET tmsarch-cli)
  add_test(NAME mpi_study_equals_single_process
           COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/check_mpi_study.sh" $<TARGET_FILE:tmsarch-cli>
                   $<TARGET_FILE:tmsarch-mpi> "${PROJECT_SOURCE_DIR}/tests/faults/data/small-project.json"
                   "${CMAKE_CURRENT_BINARY_DIR}/mpi-study")
  set_tests_properties(mpi_study_equals_single_process PROPERTIES LABELS "mpi;faults" SKIP_RETURN_CODE 77
                       TIMEOUT 600)
  # A screened study runs two passes over the ranks (docs/method.md#screening).
  add_test(NAME mpi_screened_study_equals_single_process
           COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/check_mpi_study.sh" $<TARGET_FILE:tmsarch-cli>
                   $<TARGET_FILE:tmsarch-mpi> "${PROJECT_SOURCE_DIR}/tests/faults/data/small-project.json"
                   "${CMAKE_CURRENT_BINARY_DIR}/mpi-screened-study" --screen 1)
  set_tests_properties(mpi_screened_study_equals_single_process PROPERTIES LABELS "mpi;faults" SKIP_RETURN_CODE 77
                       TIMEOUT 600)
  # The robust front's re-simulations go over the ranks as tasks numbered
  # sample x architectures + architecture (docs/method.md#robust-front).
  add_test(NAME mpi_robust_study_equals_single_process
           COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/check_mpi_study.sh" $<TARGET_FILE:tmsarch-cli>
                   $<TARGET_FILE:tmsarch-mpi> "${PROJECT_SOURCE_DIR}/tests/faults/data/small-project.json"
                   "${CMAKE_CURRENT_BINARY_DIR}/mpi-robust-study" --uncertainty 3)
  set_tests_properties(mpi_robust_study_equals_single_process PROPERTIES LABELS "mpi;faults" SKIP_RETURN_CODE 77
                       TIMEOUT 600)
  # OpenMPI's plugins (MCA components it dlopens and unloads again) leak at
  # MPI_Finalize; their frames have no module name left, so an LSan
  # suppression cannot name them. Under the sanitizers these two tests keep
  # every address and undefined-behaviour check and leave out leak checking.
  if(TMSARCH_SANITIZE)
    set_tests_properties(mpi_study_equals_single_process mpi_screened_study_equals_single_process
                         mpi_robust_study_equals_single_process PROPERTIES
                         ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:suppressions=${PROJECT_SOURCE_DIR}/tests/sanitizers/asan.supp")
  endif()
endif()
