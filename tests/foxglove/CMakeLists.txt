# Foxglove's own libraries as the judge of what tacsim writes (docs/foxglove.md): run.mcap of
# `tacsim batch --mcap` and `tacsim export --mcap`, and an exported rosbag MCAP, read with
# @mcap/core, @foxglove/schemas, @foxglove/rosmsg and @foxglove/rosmsg2-serialization installed
# from the npm registry into the build tree (npm-judge/) on first use; bags written with those
# libraries from a run's log.csv (write_bag.js) replay to the run's estimate. Skipped (exit 77) when
# node, npm or the registry is not there.
add_test(NAME foxglove.run_mcap_judged_by_foxglove
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_foxglove.sh $<TARGET_FILE:tacsim>
          ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/npm-judge ${CMAKE_CURRENT_BINARY_DIR}/out)
set_tests_properties(foxglove.run_mcap_judged_by_foxglove PROPERTIES
  LABELS integration TIMEOUT 600 SKIP_RETURN_CODE 77)
