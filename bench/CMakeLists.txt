# Google Benchmark targets (Debian libbenchmark-dev), one binary per component, each linking only
# its component's library. Every binary is also a ctest (label unit) with a tiny
# --benchmark_min_time, so the benchmarks cannot rot; the figures come from running the binaries
# (docs/results/performance.md). Synthetic inputs reuse the header-only helpers of tests/.
function(tacsim_add_benchmark name)
  cmake_parse_arguments(B "" "" "SOURCES;LIBS;INCLUDES" ${ARGN})
  add_executable(${name} ${B_SOURCES})
  target_link_libraries(${name} PRIVATE ${B_LIBS} benchmark::benchmark benchmark::benchmark_main)
  target_include_directories(${name} PRIVATE ${B_INCLUDES})
  tacsim_target_warnings(${name})
  if(TACSIM_BUILD_TESTS)
    add_test(NAME bench.${name} COMMAND ${name} --benchmark_min_time=0.01)
    # a benchmark that calls SkipWithError prints this; the binary still exits 0
    set_tests_properties(bench.${name} PROPERTIES LABELS unit TIMEOUT 120
                         FAIL_REGULAR_EXPRESSION "ERROR OCCURRED")
  endif()
endfunction()

tacsim_add_benchmark(tacsim_bench_estimator
  SOURCES estimator_bench.cc
  LIBS tacsim_estimator)
tacsim_add_benchmark(tacsim_bench_control
  SOURCES control_bench.cc
  LIBS tacsim_control
  INCLUDES ${PROJECT_SOURCE_DIR}/tests/control)
tacsim_add_benchmark(tacsim_bench_sensors
  SOURCES sensors_bench.cc
  LIBS tacsim_sensors
  INCLUDES ${PROJECT_SOURCE_DIR}/tests/sensors)
tacsim_add_benchmark(tacsim_bench_metrics
  SOURCES metrics_bench.cc
  LIBS tacsim_metrics
  INCLUDES ${PROJECT_SOURCE_DIR}/tests/metrics)

# all benchmarks at once: cmake --build BUILD --target tacsim_benchmarks
add_custom_target(tacsim_benchmarks DEPENDS tacsim_bench_estimator tacsim_bench_control
                                            tacsim_bench_sensors tacsim_bench_metrics)
