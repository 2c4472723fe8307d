# A run whose mission did not complete: `tacsim run` says so and exits 4, `tacsim check` fails it
# naming the outcome, unless its expect: names that outcome.
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${TACSIM} run ${SCENARIO} --out ${OUT}/short --set duration_s=12
  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 4)
  message(FATAL_ERROR "run ending before its mission: exit ${code}, want 4\n${out}${err}")
endif()
if(NOT out MATCHES "mission duration_elapsed")
  message(FATAL_ERROR "tacsim run does not print the mission outcome:\n${out}")
endif()
if(NOT err MATCHES "warning: .*duration_s = 12 is shorter than the mission's estimated")
  message(FATAL_ERROR "no duration warning before the run:\n${err}")
endif()
file(READ ${OUT}/short/metrics.json metrics)
string(JSON outcome GET "${metrics}" mission_outcome)
string(JSON status GET "${metrics}" status)
if(NOT outcome STREQUAL "duration_elapsed" OR NOT status STREQUAL "ok")
  message(FATAL_ERROR "metrics.json: mission_outcome ${outcome} status ${status}, want "
                      "duration_elapsed and ok (the simulation itself was fine)")
endif()
execute_process(COMMAND ${TACSIM} check ${OUT}/short --allow-no-bands
  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 1 OR NOT out MATCHES "FAIL mission_outcome = duration_elapsed, want == completed")
  message(FATAL_ERROR "check of an incomplete mission: exit ${code}\n${out}${err}")
endif()
# the scenario expects that outcome: the check passes
execute_process(COMMAND ${TACSIM} run ${SCENARIO} --out ${OUT}/expected --set duration_s=12
  --set expect.mission_outcome=duration_elapsed
  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
execute_process(COMMAND ${TACSIM} check ${OUT}/expected -v
  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0 OR NOT out MATCHES "ok   mission_outcome = duration_elapsed")
  message(FATAL_ERROR "check of an expected outcome: exit ${code}\n${out}${err}")
endif()
# an unknown outcome name is bad input with a suggestion
execute_process(COMMAND ${TACSIM} run ${SCENARIO} --out ${OUT}/bad
  --set expect.mission_outcome=complete RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 2 OR NOT err MATCHES "expect.mission_outcome.equals: unknown mission outcome 'complete'.*did you mean 'completed'")
  message(FATAL_ERROR "unknown outcome: exit ${code}\n${err}")
endif()
