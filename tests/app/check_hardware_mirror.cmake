# The estimator's trackball constants follow the sensor's: a run that changes only
# sensors.trackball.counts_per_rev warns about nothing and its resolved scenario.yaml holds the
# same value under estimator:; an explicit mismatch runs too, with exactly one warning line that
# names both keys. -DTACSIM=... -DSCENARIO=... -DOUT=...
file(REMOVE_RECURSE ${OUT})
set(short --set duration_s=1 --force)
# a 1 s run ends before its mission (exit 4, and one duration warning, which is not this test's)
macro(drop_duration_warning)
  string(REGEX REPLACE "[^\n]*is shorter than the mission's estimated[^\n]*\n?" "" err "${err}")
endmacro()

execute_process(COMMAND ${TACSIM} run ${SCENARIO} ${short} --out ${OUT}/follows
                        --set sensors.trackball.counts_per_rev=850
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
drop_duration_warning()
if(NOT rc EQUAL 4)
  message(FATAL_ERROR "run with sensors.trackball.counts_per_rev=850 exited ${rc}:\n${out}${err}")
endif()
if(err MATCHES "warning")
  message(FATAL_ERROR "a sensor change alone must not warn:\n${err}")
endif()
file(READ ${OUT}/follows/scenario.yaml resolved)
string(REGEX MATCH "estimator:.*" estimator_part "${resolved}")
if(NOT estimator_part MATCHES "counts_per_rev: 850")
  message(FATAL_ERROR "estimator.counts_per_rev did not follow the sensor's 850 in "
                      "${OUT}/follows/scenario.yaml")
endif()

execute_process(COMMAND ${TACSIM} run ${SCENARIO} ${short} --out ${OUT}/mismatch
                        --set sensors.trackball.counts_per_rev=850
                        --set estimator.counts_per_rev=425
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
drop_duration_warning()
if(NOT rc EQUAL 4)
  message(FATAL_ERROR "run with an explicit mismatch exited ${rc}:\n${out}${err}")
endif()
string(REGEX MATCHALL "[^\n]*warning[^\n]*" warnings "${err}")
list(LENGTH warnings n)
if(NOT n EQUAL 1)
  message(FATAL_ERROR "an explicit mismatch must print exactly one warning line, got ${n}:\n${err}")
endif()
foreach(key estimator.counts_per_rev sensors.trackball.counts_per_rev)
  string(FIND "${warnings}" "${key}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the mismatch warning does not name ${key}: ${warnings}")
  endif()
endforeach()
message(STATUS "mismatch warning: ${warnings}")
