# The companion-computer build: configures this source tree with TACSIM_ONBOARD_ONLY and with
# MuJoCo, yaml-cpp, GLFW, OSMesa (pkg-config) and nlohmann_json made unfindable, builds and
# installs the onboard libraries with the default options, checks that the install holds no
# test hook (no getenv in the libraries, no test defect named in a header: the shipped build has
# none of the mutation check's defects), and builds and runs the out-of-tree consumer against it.
# Inputs: -DSOURCE_DIR -DWORK -DCONSUMER_SRC -DCMAKE_GENERATOR_NAME -DNM
cmake_minimum_required(VERSION 3.16)
include(${CMAKE_CURRENT_LIST_DIR}/consumer_check.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/no_test_hooks_check.cmake)

file(REMOVE_RECURSE "${WORK}")
execute_process(COMMAND ${CMAKE_COMMAND} -S "${SOURCE_DIR}" -B "${WORK}/build"
                        -G "${CMAKE_GENERATOR_NAME}" -DCMAKE_BUILD_TYPE=Release
                        -DTACSIM_ONBOARD_ONLY=ON
                        -DCMAKE_DISABLE_FIND_PACKAGE_mujoco=ON
                        -DCMAKE_DISABLE_FIND_PACKAGE_yaml-cpp=ON
                        -DCMAKE_DISABLE_FIND_PACKAGE_glfw3=ON
                        -DCMAKE_DISABLE_FIND_PACKAGE_PkgConfig=ON
                        -DCMAKE_DISABLE_FIND_PACKAGE_nlohmann_json=ON
                        -DCMAKE_DISABLE_FIND_PACKAGE_CLI11=ON
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "TACSIM_ONBOARD_ONLY does not configure without the simulator's "
                      "dependencies:\n${out}${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build "${WORK}/build" -j 2
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the onboard-only build failed:\n${out}${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --install "${WORK}/build" --prefix "${WORK}/prefix"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "installing the onboard-only build failed:\n${out}${err}")
endif()
if(EXISTS "${WORK}/prefix/bin/tacsim" OR EXISTS "${WORK}/prefix/share/tacsim")
  message(FATAL_ERROR "the onboard-only install holds the simulator")
endif()
check_no_test_hooks("${WORK}/prefix")
# the simulator (the full build's binary) records a flight on the tactile feedback through a
# contact loss; the onboard-only stack, built apart with the default options, must reproduce it
execute_process(COMMAND "${TACSIM_BIN}" run "${RECORD_SCENARIO}" --flight-record --force
                        --out "${WORK}/recorded"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "recording ${RECORD_SCENARIO} with ${TACSIM_BIN} failed:\n${out}${err}")
endif()
build_and_run_consumer("${WORK}/prefix" "${WORK}/consumer" "${WORK}/recorded/flight_record.txt")
