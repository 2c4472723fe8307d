# rosbag2 bags read directly (src/rosbag) against the bags of tests/data/rosbag2 (ORIGIN.md)
tacsim_add_test(NAME rosbag_unit_tests
  SOURCES bag_test.cc cdr_test.cc failure_modes_test.cc mcap_file_writer_test.cc mcap_index_test.cc
          writer_test.cc
  LIBS tacsim_rosbag PkgConfig::TACSIM_ZSTD PkgConfig::TACSIM_LZ4
  LABELS unit)

# every failure mode of the reader (bad_bags.h) through `tacsim bag info`, `bag echo` and
# `replay`: exit 2, the exact message
tacsim_add_test(NAME rosbag_cli_tests
  SOURCES bag_cli_test.cc
  LIBS tacsim_rosbag PkgConfig::TACSIM_ZSTD PkgConfig::TACSIM_LZ4
  LABELS integration)
target_compile_definitions(rosbag_cli_tests PRIVATE
  TACSIM_BINARY="$<TARGET_FILE:tacsim>"
  TACSIM_TEST_OUT="${CMAKE_CURRENT_BINARY_DIR}/cli_out")
add_dependencies(rosbag_cli_tests tacsim)
# building the unit tests also builds the integration test (as metrics_unit_tests does)
add_dependencies(rosbag_unit_tests rosbag_cli_tests)

# `tacsim bag info` on a real bag (its topics and counts) and on a corrupt file (exit 2, one line
# that names the file)
add_test(NAME rosbag.bag_info_cli
  COMMAND ${CMAKE_COMMAND} -DTACSIM=$<TARGET_FILE:tacsim>
          -DDATA=${PROJECT_SOURCE_DIR}/tests/data/rosbag2 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_bag_info.cmake)
set_tests_properties(rosbag.bag_info_cli PROPERTIES LABELS integration TIMEOUT 120)

# round trips of simulated runs (the five paper sets, a slip fault, a dual-ball run): run -> bag
# (sqlite3 and MCAP, `tacsim export`) -> `tacsim replay` reproduces the run's estimate -> log.csv
# -> `tacsim replay --check-identical` (check_round_trips.py)
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME rosbag.round_trips
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_round_trips.py
          $<TARGET_FILE:tacsim> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/round_trips)
set_tests_properties(rosbag.round_trips PROPERTIES LABELS integration TIMEOUT 300)
