# `tacsim batch` and `tacsim merge` end to end on tiny scenarios (integration label).
set(_tacsim $<TARGET_FILE:tacsim>)
set(_data ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(_out ${CMAKE_CURRENT_BINARY_DIR}/out)

# 2 scenarios x 2 trials: 4 run folders, the summary files, exit 0
add_test(NAME batch.small_batch_end_to_end
  COMMAND ${CMAKE_COMMAND} -DTACSIM=${_tacsim} -DDATA=${_data} -DOUT=${_out}/small
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_small_batch.cmake)
# --plots: the figures too, drawn in-process, and their folder printed (scripts/run uses it)
add_test(NAME batch.plots_draws_the_figures
  COMMAND ${CMAKE_COMMAND} -DTACSIM=${_tacsim} -DDATA=${_data} -DOUT=${_out}/plots
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_batch_plots.cmake)
# a diverging run and a run that exits without metrics.json fail alone; the rest completes; exit 1
add_test(NAME batch.failed_runs_are_reported
  COMMAND ${CMAKE_COMMAND} -DTACSIM=${_tacsim} -DDATA=${_data} -DOUT=${_out}/failed
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_failed_runs.cmake)
# a bad scenario: file:line:col, exit 2, nothing runs
add_test(NAME batch.bad_scenario_does_not_start
  COMMAND ${CMAKE_COMMAND} -DTACSIM=${_tacsim} -DDATA=${_data} -DOUT=${_out}/bad
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_bad_scenario.cmake)
# killed mid-batch, then resumed: only the unfinished runs run again
add_test(NAME batch.resume_reruns_only_unfinished
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_resume.sh ${_tacsim} ${_data} ${_out}/resume)
# shards 1/2 and 2/2 merged: the same summary as the unsharded batch
add_test(NAME batch.merged_shards_match_unsharded
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_shards.sh ${_tacsim} ${_data} ${_out}/shards)
# -j 1 and -j 2 give bit-identical logs
add_test(NAME batch.logs_identical_across_job_counts
  COMMAND ${CMAKE_COMMAND} -DTACSIM=${_tacsim} -DDATA=${_data} -DOUT=${_out}/jobs
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_jobs_determinism.cmake)

set_tests_properties(batch.small_batch_end_to_end batch.failed_runs_are_reported
  batch.plots_draws_the_figures
  batch.logs_identical_across_job_counts
  batch.bad_scenario_does_not_start batch.resume_reruns_only_unfinished
  batch.merged_shards_match_unsharded PROPERTIES LABELS integration TIMEOUT 300)

# two runners on one folder split the runs: each run simulated once, no failure, exit 0 from
# both, the summary of a single runner (8 quick examples; the paper campaign with -j 1 each)
set(_quick ${PROJECT_SOURCE_DIR}/scenarios/examples/quick_line.yaml)
add_test(NAME batch.two_runners_share_one_folder
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_two_runners.sh ${_tacsim} ${_out}/two_runners 1
          ${_quick} --trials 8)
add_test(NAME batch.two_runners_share_the_paper_campaign
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_two_runners.sh ${_tacsim} ${_out}/two_runners_paper
          1 ${PROJECT_SOURCE_DIR}/scenarios/paper)
# a runner killed with SIGKILL: its claims are stale, another runner takes them over
add_test(NAME batch.killed_runner_is_taken_over
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_killed_runner.sh ${_tacsim} ${_out}/killed_runner
          ${_quick} --trials 8)
set_tests_properties(batch.two_runners_share_one_folder batch.two_runners_share_the_paper_campaign
  batch.killed_runner_is_taken_over PROPERTIES LABELS integration TIMEOUT 300)

# the claim primitive of a batch folder's runs (src/campaign/run_claim.cc; nothing calls MuJoCo)
tacsim_add_test(NAME batch_claim_unit_tests
  SOURCES run_claim_test.cc
  LIBS tacsim_campaign
  LABELS unit)

# the process pool of a batch (src/campaign/batch_runner.cc) with real /bin/sh children: its tail
# hook and that it reaps only its own children
tacsim_add_test(NAME batch_pool_unit_tests
  SOURCES child_pool_test.cc
  LIBS tacsim_campaign
  LABELS unit)

# the status of a finished run: what the batch writes for a run without metrics.json and reads
# back (src/campaign/run_outcome.cc, the words of run_status.h)
tacsim_add_test(NAME batch_outcome_unit_tests
  SOURCES run_outcome_test.cc
  LIBS tacsim_campaign
  LABELS unit)
