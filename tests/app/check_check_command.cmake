# `tacsim check`: exit 0 when the bands hold, 1 listing each failed band with its value, 2 for a
# folder without runs; an unknown metric in expect: is a scenario error (exit 2 at load)
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${TACSIM} run ${SCENARIO} --out ${OUT}/run
                        "--set=expect={coverage_pct: {min: 101}, tcp_error_final_m: {max: 1}}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "tacsim run exited ${rc}: ${out}${err}")
endif()
execute_process(COMMAND ${TACSIM} check ${OUT}/run RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(NOT rc EQUAL 1)
  message(FATAL_ERROR "coverage_pct >= 101 cannot hold, yet tacsim check exited ${rc}: ${out}")
endif()
if(NOT out MATCHES "FAIL coverage_pct = [0-9.]+, want >= 101")
  message(FATAL_ERROR "the failed band and its measured value are not listed: ${out}")
endif()
if(out MATCHES "FAIL tcp_error_final_m")
  message(FATAL_ERROR "tcp_error_final_m <= 1 m holds but is listed as failed: ${out}")
endif()

# the resolved scenario.yaml of the run folder carries the bands: edit them to hold
file(READ ${OUT}/run/scenario.yaml yaml)
string(REPLACE "min: 101" "min: 0" yaml "${yaml}")
file(WRITE ${OUT}/run/scenario.yaml "${yaml}")
execute_process(COMMAND ${TACSIM} check ${OUT}/run RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "bands that hold: tacsim check exited ${rc}: ${out}${err}")
endif()

execute_process(COMMAND ${TACSIM} check ${OUT}/nothing-here RESULT_VARIABLE rc
                OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 2)
  message(FATAL_ERROR "a folder without runs: exit ${rc}, want 2 (${err})")
endif()

execute_process(COMMAND ${TACSIM} run ${SCENARIO} --out ${OUT}/bad
                        "--set=expect={coverage_percent: {min: 90}}"
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "expect.coverage_percent: unknown metric"
   OR NOT err MATCHES "did you mean 'coverage_pct'")
  message(FATAL_ERROR "an unknown expect metric: exit ${rc}, want 2 with a did-you-mean: ${err}")
endif()
