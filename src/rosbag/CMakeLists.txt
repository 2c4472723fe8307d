# tacsim_rosbag: rosbag2 bags (a bag folder with or without metadata.yaml, or one .db3 / .mcap
# file), the MCAP record reader, the sqlite3 storage and the CDR decoder of the message types a
# tactile-odometry flight records. No MuJoCo.
add_library(tacsim_rosbag
  bag.cc
  cdr.cc
  mcap.cc
  messages.cc
  sqlite_storage.cc)
target_include_directories(tacsim_rosbag PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(tacsim_rosbag PRIVATE yaml-cpp PkgConfig::TACSIM_SQLITE3
                      PkgConfig::TACSIM_ZSTD PkgConfig::TACSIM_LZ4)
tacsim_target_warnings(tacsim_rosbag)
