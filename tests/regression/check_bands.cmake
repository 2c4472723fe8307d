# Runs a batch of SCENARIOS (a ';'-list) and `tacsim check` on it.
#   EXPECT=pass   every run finishes ok and meets its expect: bands (exit 0)
#   EXPECT=fail   with TACSIM_TEST_DEFECT=${BREAK}: every run finishes ok, and `tacsim
#                 check` exits 1 with a failed band in every run, among them one matching
#                 MUST_FAIL (a regex on the metric name)
#   EXPECT=fail_pooled  likewise broken with ${BREAK}: every run finishes ok, and `tacsim check`
#                 exits 1 with, for every scenario of the batch, a failed pooled (expect_batch:)
#                 band matching MUST_FAIL, missed by at least MARGIN (in the band's unit); the
#                 per-run bands may hold (the defect is smaller than their spread)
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
if(EXPECT STREQUAL "fail_pooled")
  # walk the pooled blocks: "DIR/summary.json [NAME, N trials pooled]: ..." then its FAIL lines
  string(REPLACE "\n" ";" lines "${out}")
  set(scenario "")
  set(blocks 0)
  set(caught "")
  foreach(line IN LISTS lines)
    if(line MATCHES "summary.json \\[([^,]+), [0-9]+ trials pooled\\]")
      set(scenario ${CMAKE_MATCH_1})
      math(EXPR blocks "${blocks} + 1")
    elseif(line MATCHES "^  FAIL pooled ${MUST_FAIL}[^ ]* = ([-0-9.e+]+), want (>=|<=) ([-0-9.e+]+)"
           AND NOT scenario STREQUAL "")
      # by how much the pooled value misses its bound
      if(CMAKE_MATCH_2 STREQUAL ">=")
        set(miss "${CMAKE_MATCH_3} - ${CMAKE_MATCH_1}")
      else()
        set(miss "${CMAKE_MATCH_1} - ${CMAKE_MATCH_3}")
      endif()
      execute_process(COMMAND python3 -c "import sys; sys.exit(0 if ${miss} >= ${MARGIN} else 1)"
                      RESULT_VARIABLE short)
      if(short EQUAL 0)
        list(APPEND caught ${scenario})
      endif()
    elseif(NOT line MATCHES "^  ")
      set(scenario "")
    endif()
  endforeach()
  list(LENGTH scenarios want)
  if(NOT blocks EQUAL want)
    message(FATAL_ERROR "estimator broken with ${BREAK}: ${blocks} pooled blocks for ${want} "
                        "scenarios (no expect_batch: bands?)\n${out}")
  endif()
  list(REMOVE_DUPLICATES caught)
  list(LENGTH caught got)
  if(NOT got EQUAL want)
    message(FATAL_ERROR "estimator broken with ${BREAK}: a pooled '${MUST_FAIL}' band missed by "
                        ">= ${MARGIN} in ${got} of ${want} scenarios (${caught})\n${out}")
  endif()
  message(STATUS "caught ${BREAK} on the pooled ${MUST_FAIL} bands of ${caught}:\n${out}")
  return()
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
