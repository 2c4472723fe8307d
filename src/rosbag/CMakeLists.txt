# tacsim_rosbag: rosbag2 bags (a bag folder with or without metadata.yaml, or one .db3 / .mcap
# file), the MCAP record reader, the sqlite3 storage and the CDR decoder of the message types a
# tactile-odometry flight records, and the bag writer (sqlite3, MCAP) with the CDR encoder. No
# MuJoCo.
add_library(tacsim_rosbag
  bag.cc
  bag_writer.cc
  cdr.cc
  cdr_encoder.cc
  mcap.cc
  mcap_chunk_builder.cc
  mcap_file_writer.cc
  mcap_writer.cc
  message_definitions.cc
  message_encoders.cc
  messages.cc
  sqlite_storage.cc
  sqlite_writer.cc)
target_include_directories(tacsim_rosbag PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(tacsim_rosbag PRIVATE yaml-cpp PkgConfig::TACSIM_SQLITE3
                      PkgConfig::TACSIM_ZSTD PkgConfig::TACSIM_LZ4 PkgConfig::TACSIM_ZLIB)
tacsim_target_warnings(tacsim_rosbag)
