# One golden case: run SCENARIO with SEED into OUT, then compare with GOLDEN. With BREAK set
# (the golden check's self-test) the estimator is broken on purpose and the compare must fail.
file(REMOVE_RECURSE ${OUT})
if(BREAK)
  set(ENV{TACSIM_TEST_DEFECT} ${BREAK})
endif()
execute_process(COMMAND ${TACSIM} run ${SCENARIO} --seed ${SEED} --out ${OUT}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "tacsim run exited ${rc}:\n${out}${err}")
endif()
execute_process(COMMAND ${PYTHON} ${SCRIPT} compare ${OUT} ${GOLDEN}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(BREAK)
  # a detected change is exit status 1 (a normal exit; a signal gives a text such as
  # "Segmentation fault") with the "values moved beyond tolerance" message; a crash (a Python
  # traceback, also exit status 1, or a signal) is no detected change
  if(rc EQUAL 0)
    message(FATAL_ERROR "estimator broken with ${BREAK}, but the golden compare passed:\n${out}")
  endif()
  if(NOT rc STREQUAL "1")
    message(FATAL_ERROR "golden compare of ${BREAK} did not exit normally with status 1 "
                        "(got '${rc}'): a crash is no detected change:\n${out}${err}")
  endif()
  if(err MATCHES "Traceback")
    message(FATAL_ERROR "golden compare of ${BREAK} crashed (Python traceback):\n${err}")
  endif()
  if(NOT err MATCHES "golden: [^\n]*: [0-9]+ values moved beyond tolerance")
    message(FATAL_ERROR "golden compare of ${BREAK} exited 1 without the 'values moved beyond "
                        "tolerance' message:\n${out}${err}")
  endif()
  message(STATUS "golden compare caught ${BREAK}:\n${err}")
  return()
endif()
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${out}${err}")
endif()
message(STATUS "${out}")
