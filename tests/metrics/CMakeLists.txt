# metrics: statistics, on/off-track errors and segmentation, coverage, per-run metrics and
# metrics.json, contact phase, replay, calibration, the real-flight CSV reader and the report
# tables, all on synthetic logs with known errors (unit); and the tacsim binary's replay,
# calibrate and report on a short simulated line mission (integration).
tacsim_add_test(NAME metrics_unit_tests
  SOURCES
    statistics_test.cc
    track_errors_test.cc
    coverage_test.cc
    expect_check_test.cc
    batch_expect_check_test.cc
    run_metrics_test.cc
    contact_phase_test.cc
    calibration_test.cc
    flight_csv_test.cc
    flight_bag_test.cc
    report_test.cc
    log_csv_test.cc
    slip_scoring_test.cc
    tum_test.cc
    run_mcap_test.cc
  LIBS tacsim_metrics
  LABELS unit)

tacsim_add_test(NAME metrics_cli_tests
  SOURCES cli_test.cc
  LIBS tacsim_metrics
  LABELS integration
  TIMEOUT 600)
target_compile_definitions(metrics_cli_tests PRIVATE
  TACSIM_BINARY="$<TARGET_FILE:tacsim>"
  TACSIM_TEST_OUT="${CMAKE_CURRENT_BINARY_DIR}/cli_out")
add_dependencies(metrics_cli_tests tacsim)
# building the unit tests also builds the integration test (so `--target tacsim
# metrics_unit_tests` is enough for ctest)
add_dependencies(metrics_unit_tests metrics_cli_tests)
