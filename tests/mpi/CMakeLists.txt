# tmsarch-mpi against tmsarch-cli study: P = 1, 2 and 3 ranks write the
# files of a single-process run, results.json byte for byte (plain, screened,
# and with the robust front). Skipped (exit 77) when mpirun is not installed.
# Run alone with `ctest -L mpi`.
if(TARGET tmsarch-mpi AND TARGET tmsarch-cli)
  # One comparison: NAME and PROJECT, then the extra study options.
  function(tmsarch_add_mpi_check_of name project)
    add_test(NAME ${name}
             COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/check_mpi_study.sh" $<TARGET_FILE:tmsarch-cli>
                     $<TARGET_FILE:tmsarch-mpi> "${project}" "${CMAKE_CURRENT_BINARY_DIR}/${name}" ${ARGN})
    set_tests_properties(${name} PROPERTIES LABELS "mpi;faults" SKIP_RETURN_CODE 77 TIMEOUT 600)
    # OpenMPI's plugins (MCA components it dlopens and unloads again) leak at
    # MPI_Finalize; their frames have no module name left, so an LSan
    # suppression cannot name them. Under the sanitizers these tests keep
    # every address and undefined-behaviour check and leave out leak checking.
    if(TMSARCH_SANITIZE)
      set_tests_properties(${name} PROPERTIES ENVIRONMENT
                           "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:suppressions=${PROJECT_SOURCE_DIR}/tests/sanitizers/asan.supp")
    endif()
  endfunction()
  # The same on the small project.
  function(tmsarch_add_mpi_check name)
    tmsarch_add_mpi_check_of(${name} "${PROJECT_SOURCE_DIR}/tests/faults/data/small-project.json" ${ARGN})
  endfunction()
  tmsarch_add_mpi_check(mpi_study_equals_single_process)
  # A screened study runs two passes over the ranks (docs/method.md#screening).
  tmsarch_add_mpi_check(mpi_screened_study_equals_single_process --screen 1)
  # The robust front's re-simulations go over the ranks as tasks numbered
  # sample x architectures + architecture (docs/method.md#robust-front).
  tmsarch_add_mpi_check(mpi_robust_study_equals_single_process --uncertainty 3)
  # Each tuned candidate's optimisation is one task; every rank holds the
  # nominal results it starts from (docs/method.md#tuning).
  tmsarch_add_mpi_check_of(mpi_tuned_study_equals_single_process "${CMAKE_CURRENT_SOURCE_DIR}/data/small-project-tuned.json"
                           --tune)
endif()
