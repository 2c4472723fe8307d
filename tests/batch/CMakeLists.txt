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
