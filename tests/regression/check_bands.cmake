# Runs a batch of SCENARIOS (a ';'-list) and `tacsim check` on it.
#   EXPECT=pass   every run finishes ok and meets its expect: bands (exit 0)
#   EXPECT=fail   with TACSIM_TEST_DEFECT=${BREAK}: every run finishes ok, and `tacsim
#                 check` exits 1 with a failed band in every run, among them one matching
#                 MUST_FAIL (a regex on the metric name)
file(REMOVE_RECURSE ${OUT})
if(BREAK)
  set(ENV{TACSIM_TEST_DEFECT} ${BREAK})
endif()
string(REPLACE "," ";" scenarios "${SCENARIOS}")
execute_process(COMMAND ${TACSIM} batch ${scenarios} -j 2 --out ${OUT}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "tacsim batch exited ${rc} (a run failed?):\n${out}${err}")
endif()
execute_process(COMMAND ${TACSIM} check ${OUT} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(EXPECT STREQUAL "pass")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "expect: bands missed (tacsim check exit ${rc}):\n${out}${err}")
  endif()
  message(STATUS "${out}")
  return()
endif()
if(NOT rc EQUAL 1)
  message(FATAL_ERROR "estimator broken with ${BREAK}, but tacsim check exited ${rc} "
                      "(want 1): the suite does not catch it\n${out}${err}")
endif()
string(REGEX MATCHALL "[^\n]*: [0-9]+ bands, 0 failed" passed "${out}")
if(passed)
  message(FATAL_ERROR "estimator broken with ${BREAK}, yet these runs met every band: "
                      "${passed}\n${out}")
endif()
if(NOT out MATCHES "FAIL ${MUST_FAIL}")
  message(FATAL_ERROR "estimator broken with ${BREAK}: no failed band matches '${MUST_FAIL}'\n"
                      "${out}")
endif()
message(STATUS "caught ${BREAK}:\n${out}")
