# The Slurm path on a real single-node Slurm (label cluster; docs/batch.md "Slurm"): installs
# slurm-wlm + munge when missing, skips (exit 77) only when that is impossible.
add_test(NAME cluster.slurm_array_and_merge_match_unsharded
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_slurm.sh $<TARGET_FILE:tacsim>
          ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/out)
set_tests_properties(cluster.slurm_array_and_merge_match_unsharded PROPERTIES
  LABELS cluster TIMEOUT 900 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
