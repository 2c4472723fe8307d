# libFuzzer targets (TACSIM_BUILD_FUZZERS=ON, clang; scripts/fuzz builds and runs them). Every
# tacsim library of this build is instrumented by cmake/TacsimSanitizers.cmake (coverage, ASan,
# UBSan); only these executables link libFuzzer's main.
function(tacsim_add_fuzzer name)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  tacsim_target_warnings(${name})
endfunction()

# scenario text -> Scenario + validation: only ScenarioError may come out
# seeds: scenarios/**/*.yaml, tests/scenario/malformed, fuzz/corpus/scenario
tacsim_add_fuzzer(fuzz_scenario tacsim_scenario)

# tacsim log.csv and real-flight CSV -> rows -> estimator replay and metrics (tacsim replay)
# seeds: fuzz/corpus/log_csv
tacsim_add_fuzzer(fuzz_log_csv tacsim_metrics)

# rosbag2 MCAP files -> records, chunks (none/zstd/lz4) and messages: only BagError may come out
# seeds: tests/data/rosbag2/mcap (ROS 2's own bags), dictionary fuzz/mcap.dict
tacsim_add_fuzzer(fuzz_mcap tacsim_rosbag)

# CDR payloads -> the flight message types of src/rosbag/messages.h: only CdrError may come out
# seeds: fuzz/corpus/cdr (first byte: the type)
tacsim_add_fuzzer(fuzz_cdr tacsim_rosbag)

# rosbag2 sqlite3 files (written to a temporary .db3) -> topics, messages and their payloads
# decoded as their types: only BagError may come out
# seeds: tests/data/rosbag2/sqlite3 (ROS 2's own bags)
tacsim_add_fuzzer(fuzz_sqlite tacsim_rosbag)

add_custom_target(fuzzers DEPENDS fuzz_scenario fuzz_log_csv fuzz_mcap fuzz_cdr fuzz_sqlite)
