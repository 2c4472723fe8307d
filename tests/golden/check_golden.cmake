# One golden case: run SCENARIO with SEED into OUT, then compare with GOLDEN. With BREAK set
# (the golden check's self-test) the estimator is broken on purpose and the compare must fail.
file(REMOVE_RECURSE ${OUT})
if(BREAK)
  set(ENV{TACSIM_TEST_BREAK_ESTIMATOR} ${BREAK})
endif()
execute_process(COMMAND ${TACSIM} run ${SCENARIO} --seed ${SEED} --out ${OUT}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "tacsim run exited ${rc}:\n${out}${err}")
endif()
execute_process(COMMAND ${PYTHON} ${SCRIPT} compare ${OUT} ${GOLDEN}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(BREAK)
  if(rc EQUAL 0)
    message(FATAL_ERROR "estimator broken with ${BREAK}, but the golden compare passed:\n${out}")
  endif()
  message(STATUS "golden compare caught ${BREAK}:\n${err}")
  return()
endif()
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${out}${err}")
endif()
message(STATUS "${out}")
