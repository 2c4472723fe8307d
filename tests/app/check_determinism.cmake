# Seeds: the same scenario and seed run twice give a bit-identical log.csv, and two trials that
# differ in --seed alone (same scenario, same --set) differ, so the seed reaches the random
# streams and `tacsim run` cannot ignore --seed. Every run carries the same per-trial
# randomization (take-off heading jitter), drawn from the seed.
file(REMOVE_RECURSE ${OUT})
set(common_args --set randomize.initial_yaw_deg=3)
function(run_trial dir seed)
  execute_process(COMMAND ${TACSIM} run ${SCENARIO} --out ${OUT}/${dir} --seed ${seed}
                          ${common_args} RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "run ${dir} (--seed ${seed}) exited ${rc}: ${err}")
  endif()
endfunction()

# the same seed twice, nothing else changed: bit-identical log.csv
run_trial(seed8_a 8)
run_trial(seed8_b 8)
file(SHA256 ${OUT}/seed8_a/log.csv a)
file(SHA256 ${OUT}/seed8_b/log.csv b)
if(NOT a STREQUAL b)
  message(FATAL_ERROR "log.csv differs between two runs with --seed 8 and nothing else changed")
endif()

# the scenario's own seed (no --seed) twice: bit-identical too
foreach(i 1 2)
  execute_process(COMMAND ${TACSIM} run ${SCENARIO} --out ${OUT}/default${i} ${common_args}
                  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "run default${i} exited ${rc}: ${err}")
  endif()
endforeach()
file(SHA256 ${OUT}/default1/log.csv d1)
file(SHA256 ${OUT}/default2/log.csv d2)
if(NOT d1 STREQUAL d2)
  message(FATAL_ERROR "log.csv differs between two runs of the scenario's own seed")
endif()

# a second trial: only --seed differs. Its log.csv and its drawn randomization must differ.
run_trial(seed9 9)
file(SHA256 ${OUT}/seed9/log.csv c)
if(a STREQUAL c)
  message(FATAL_ERROR "--seed 8 and --seed 9 gave the same log.csv: the seed does not reach "
                      "the run (is --seed ignored?)")
endif()
file(READ ${OUT}/seed8_a/metrics.json m8)
file(READ ${OUT}/seed9/metrics.json m9)
string(JSON seed8 GET "${m8}" seed)
string(JSON seed9 GET "${m9}" seed)
if(NOT seed8 EQUAL 8 OR NOT seed9 EQUAL 9)
  message(FATAL_ERROR "metrics.json seed is ${seed8} and ${seed9}, want 8 and 9")
endif()
string(JSON yaw8 GET "${m8}" randomization initial_yaw_deg)
string(JSON yaw9 GET "${m9}" randomization initial_yaw_deg)
if(yaw8 STREQUAL yaw9)
  message(FATAL_ERROR "randomization.initial_yaw_deg is ${yaw8} for both --seed 8 and --seed 9: "
                      "the two trials drew the same take-off heading")
endif()
# and a scored metric moves with the flight (this scenario's odometry counts can coincide)
string(JSON rms8 GET "${m8}" body_error_m rms)
string(JSON rms9 GET "${m9}" body_error_m rms)
if(rms8 STREQUAL rms9)
  message(FATAL_ERROR "body_error_m.rms is ${rms8} for both --seed 8 and --seed 9")
endif()
message(STATUS "seed 8: initial_yaw_deg ${yaw8}, body_error_m.rms ${rms8}; "
               "seed 9: initial_yaw_deg ${yaw9}, body_error_m.rms ${rms9}")
