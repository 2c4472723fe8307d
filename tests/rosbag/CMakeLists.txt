# rosbag2 bags read directly (src/rosbag) against the bags of tests/data/rosbag2 (ORIGIN.md)
tacsim_add_test(NAME rosbag_unit_tests
  SOURCES bag_test.cc cdr_test.cc mcap_file_writer_test.cc writer_test.cc
  LIBS tacsim_rosbag PkgConfig::TACSIM_ZSTD PkgConfig::TACSIM_LZ4
  LABELS unit)

# `tacsim bag info` on a real bag (its topics and counts) and on a corrupt file (exit 2, one line
# that names the file)
add_test(NAME rosbag.bag_info_cli
  COMMAND ${CMAKE_COMMAND} -DTACSIM=$<TARGET_FILE:tacsim>
          -DDATA=${PROJECT_SOURCE_DIR}/tests/data/rosbag2 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_bag_info.cmake)
set_tests_properties(rosbag.bag_info_cli PROPERTIES LABELS integration TIMEOUT 120)
