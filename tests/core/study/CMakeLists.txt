tmsarch_add_gtest(test_study
  SOURCES ParetoTest.cpp ObjectiveTest.cpp StudyPipelineTest.cpp ResultsFilesTest.cpp
          StudyDirectoryTest.cpp StudyDirectoryReaderTest.cpp
          ModeSequencesTest.cpp DecisionTreeTest.cpp ConfusionTest.cpp ArchitectureFeaturesTest.cpp
          FrontExplanationTest.cpp ScenarioResultCodecTest.cpp EnumerationFilesTest.cpp StudyJournalTest.cpp ScreeningFunnelTest.cpp
          RobustFrontTest.cpp StudyMetricsTest.cpp ParetoNTest.cpp ObjectiveTermsTest.cpp BoundedMinimizerTest.cpp
  LIBS tmsarch_study)

# The pipeline on the real stages (needs every stage library).
tmsarch_add_gtest(test_study_real SOURCES RealStudyTest.cpp ScenarioCyclesTest.cpp TuningTest.cpp LIBS tmsarch_study)

# The front and its neighbours at the default tolerances and at 1e-8
# (docs/method.md#solver).
tmsarch_add_gtest(test_study_convergence SOURCES ConvergenceTest.cpp LIBS tmsarch_study)

# tmsarch-cli study end to end: every output file, one time series per
# architecture and scenario, and exit code 2 for bad input.
if(TARGET tmsarch-cli)
  set(study_out "${CMAKE_CURRENT_BINARY_DIR}/cli-study-out")
  # A build without the Qt layers (the sanitizer build) writes no PDF.
  set(study_files "results.json results.csv run.json report.html features.json")
  if(TARGET tmsarch_pdf)
    string(APPEND study_files " report.pdf")
  endif()
  add_test(NAME cli_study_writes_every_output
           COMMAND sh -c [=[
rm -rf "$1" && "$0" study --sequences 2 --threads 2 --out "$1" >/dev/null 2>&1 || exit 1
for f in $2; do test -s "$1/$f" || { echo "missing $f"; exit 1; }; done
archs=$(ls "$1/architectures" | wc -l)
test "$archs" -ge 1 || exit 1
test "$(ls "$1/timeseries" | wc -l)" -eq $((13 * archs)) || { echo "time series count"; exit 1; }
grep -q '<figure id="fig-pareto">' "$1/report.html" || exit 1
grep -q "<section id=\"explain\">" "$1/report.html" || exit 1
grep -q "\"format\": \"tmsarch-features/1\"" "$1/features.json" || exit 1
"$0" explain "$1" --json "$1.features.json" >/dev/null && cmp "$1.features.json" "$1/features.json" || { echo "explain differs from the study"; exit 1; }
echo ok]=] $<TARGET_FILE:tmsarch-cli> "${study_out}" "${study_files}")
  set_tests_properties(cli_study_writes_every_output PROPERTIES
                       ENVIRONMENT "QT_QPA_PLATFORM=offscreen" PASS_REGULAR_EXPRESSION "^ok" TIMEOUT 120)
  # --threads 0 means every core, as for enumerate; a negative count is refused.
  # The screening funnel: the results say which stage each architecture reached.
  add_test(NAME cli_study_screen_says_each_stage
           COMMAND sh -c [=[
rm -rf "$1" && "$0" study --sequences 20 --screen 3 --threads 2 --timeseries none --no-pdf --out "$1" >"$1.out" 2>&1 || exit 1
grep -q '"stage": "screened"' "$1/results.json" || { echo "no screened stage"; exit 1; }
grep -q '"stage": "full"' "$1/results.json" || { echo "no full stage"; exit 1; }
grep -q '"stage_reason": "rank 1 of ' "$1/results.json" || { echo "no reason"; exit 1; }
grep -q "Screening funnel: " "$1/report.html" || { echo "report has no stage counts"; exit 1; }
grep -q "^screening: " "$1.out" || { echo "terminal has no stage counts"; exit 1; }
echo ok]=] $<TARGET_FILE:tmsarch-cli> "${study_out}-screen")
  set_tests_properties(cli_study_screen_says_each_stage PROPERTIES
                       ENVIRONMENT "QT_QPA_PLATFORM=offscreen" PASS_REGULAR_EXPRESSION "^ok" TIMEOUT 120)
  # The robust front (docs/method.md#robust-front) on the real stages: every
  # output carries it, results do not depend on the thread count, and
  # --uncertainty 0 writes what a study without the option writes.
  add_test(NAME cli_study_robust_front
           COMMAND sh -c [=[
rm -rf "$1" "$1-t1" "$1-0" "$1-none"
"$0" study --sequences 6 --uncertainty 3 --threads 2 --timeseries none --no-pdf --out "$1" >"$1.out" 2>&1 || exit 1
"$0" study --sequences 6 --uncertainty 3 --threads 1 --timeseries none --no-pdf --out "$1-t1" >/dev/null 2>&1 || exit 1
cmp "$1/results.json" "$1-t1/results.json" || { echo "results depend on the thread count"; exit 1; }
cmp "$1/results.csv" "$1-t1/results.csv" || { echo "csv depends on the thread count"; exit 1; }
grep -q '"p_pareto": ' "$1/results.json" || { echo "no robustness"; exit 1; }
grep -q '"uncertainty": {' "$1/results.json" || { echo "no study.uncertainty"; exit 1; }
head -1 "$1/results.csv" | grep -q ',p_pareto,objective_mean,objective_std,objective_p5,objective_p95$' || { echo "csv columns"; exit 1; }
grep -q '<section id="robust">' "$1/report.html" || { echo "no report section"; exit 1; }
grep -q "^robust front over 3 parameter samples: " "$1.out" || { echo "terminal"; exit 1; }
"$0" study --sequences 6 --uncertainty 0 --threads 2 --timeseries none --no-pdf --out "$1-0" >/dev/null 2>&1 || exit 1
"$0" study --sequences 6 --threads 2 --timeseries none --no-pdf --out "$1-none" >/dev/null 2>&1 || exit 1
cmp "$1-0/results.json" "$1-none/results.json" || { echo "--uncertainty 0 changed results.json"; exit 1; }
grep -q 'robustness\|uncertainty' "$1-none/results.json" && { echo "robust fields without samples"; exit 1; }
echo ok]=] $<TARGET_FILE:tmsarch-cli> "${study_out}-robust")
  set_tests_properties(cli_study_robust_front PROPERTIES
                       ENVIRONMENT "QT_QPA_PLATFORM=offscreen" PASS_REGULAR_EXPRESSION "^ok" TIMEOUT 300)
  foreach(bad "--threads;-1" "--sequences;-3" "--screen;-1" "--uncertainty;-1" "--uncertainty-seed;-2" "--cycle;/nonexistent.csv" "--timeseries;some")
    string(REPLACE ";" "_" name "${bad}")
    add_test(NAME cli_study_rejects${name}
             COMMAND sh -c [=["$0" study --out "$1" $2 $3 2>&1; test $? -eq 2]=] $<TARGET_FILE:tmsarch-cli>
                     "${study_out}-bad" ${bad})
  endforeach()
  add_test(NAME cli_study_requires_out COMMAND sh -c [=["$0" study 2>&1; test $? -eq 2]=] $<TARGET_FILE:tmsarch-cli>)
  set_tests_properties(cli_study_requires_out PROPERTIES PASS_REGULAR_EXPRESSION "--out DIR is required")
endif()
