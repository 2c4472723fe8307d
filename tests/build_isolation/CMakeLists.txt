# The onboard libraries (src/estimator, src/control, src/onboard) must not see MuJoCo, yaml-cpp, GL/GLFW or
# file I/O, nor hold a test-only switch. This test preprocesses every one of their sources with
# only src/, the generated parameter headers (<build>/generated, cmake/TacsimParams.cmake) and
# Eigen on the include path and fails on any such header in the full transitive
# include list, on any mention of a sabotage switch, and it checks that their CMake targets link
# nothing but tacsim_core and Eigen.
get_target_property(_eigen_inc Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
get_target_property(_est_links tacsim_estimator LINK_LIBRARIES)
get_target_property(_ctl_links tacsim_control LINK_LIBRARIES)
get_target_property(_stack_links tacsim_onboard LINK_LIBRARIES)
add_test(NAME build_isolation.onboard_libraries
  COMMAND ${CMAKE_COMMAND}
          -DCXX=${CMAKE_CXX_COMPILER}
          -DSRC=${PROJECT_SOURCE_DIR}/src
          -DGENERATED=${TACSIM_GENERATED_DIR}
          -DEIGEN_INC=${_eigen_inc}
          "-DLINKS=${_est_links}|${_ctl_links}"
          "-DSTACK_LINKS=${_stack_links}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_isolation.cmake)
set_tests_properties(build_isolation.onboard_libraries PROPERTIES LABELS unit TIMEOUT 120)

# The include graph follows the layer table of check_layers.py (lowest first: core; estimator,
# control; onboard; sensors, faults, metrics; scenario; sim; render; campaign; app): a folder of
# src/ includes its own layer and lower ones only (a parameter schema's `includes:` too). The
# fixture holds two back-arrows, a header's and a schema's, which the check must name by file and
# line.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME build_isolation.include_layers
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py ${PROJECT_SOURCE_DIR}/src)
add_test(NAME build_isolation.include_layers_finds_back_arrow
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py
          ${CMAKE_CURRENT_SOURCE_DIR}/layer_fixture)
set_tests_properties(build_isolation.include_layers_finds_back_arrow PROPERTIES
  PASS_REGULAR_EXPRESSION
  "layer_fixture/control/back_arrow_params\\.yaml:6: error: control .*includes sim/.*layer_fixture/scenario/back_arrow\\.h:4: error: scenario .*includes sim/")

# No function of src/ is longer than 100 lines, braces included (scripts/long-functions; clang-tidy's
# readability-function-size does not count the closing brace's line, so it agrees at LineThreshold
# 99). A file that still has a longer one may
# be allow-listed below as src/FOLDER/FILE (none is today); the check fails once an allowed file
# fits, so the list only shrinks.
set(_long_function_allow)
set(_allow_args)
foreach(_file IN LISTS _long_function_allow)
  list(APPEND _allow_args --allow ${_file})
endforeach()
add_test(NAME build_isolation.function_length
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/long-functions --max 100
          ${_allow_args} ${PROJECT_SOURCE_DIR}/src)
add_test(NAME build_isolation.function_length_finds_long_function
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/long-functions --max 100
          ${CMAKE_CURRENT_SOURCE_DIR}/long_function_fixture/long.cc)
set_tests_properties(build_isolation.function_length_finds_long_function PROPERTIES
  PASS_REGULAR_EXPRESSION "long\\.cc:2: error: LongFunction is 101 lines, more than 100")
set_tests_properties(build_isolation.include_layers build_isolation.include_layers_finds_back_arrow
  build_isolation.function_length build_isolation.function_length_finds_long_function
  PROPERTIES LABELS unit TIMEOUT 60)

# Every library of src/ names its sources and parameter schemas (no file(GLOB) of *.cc or *.yaml,
# in src/ or in cmake/); the fixture holds a forgotten source, a forgotten schema and a globbing
# folder, which the check must all name.
add_test(NAME build_isolation.sources_listed_by_name
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_source_lists.py
          ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/cmake)
add_test(NAME build_isolation.sources_listed_finds_a_forgotten_file
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_source_lists.py
          ${CMAKE_CURRENT_SOURCE_DIR}/source_list_fixture)
set_tests_properties(build_isolation.sources_listed_finds_a_forgotten_file PROPERTIES
  PASS_REGULAR_EXPRESSION
  "globbed/CMakeLists.txt: collects.*lib/forgotten.cc: not named.*lib/forgotten_params.yaml: not named")
set_tests_properties(build_isolation.sources_listed_by_name
  build_isolation.sources_listed_finds_a_forgotten_file PROPERTIES LABELS unit TIMEOUT 60)
