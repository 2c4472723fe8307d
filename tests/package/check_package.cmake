# Installs the build tree into a temporary prefix, moves that prefix, and checks that
#   1. the install holds the binary, the model templates, the plot scripts, the example
#      scenarios, the onboard headers and the CMake package, and the binary holds no path of
#      the source tree's models or scripts;
#   2. the moved binary flies a short scenario with the models of its own prefix (a marker
#      comment put into the moved wall.xml must show up in the run's model.xml), with
#      TACSIM_MODEL_DIR unset and from a working directory outside the source tree;
#   3. a lone copy of the binary says how to point it at the models, and runs with
#      TACSIM_MODEL_DIR;
#   4. `tacsim report` of the moved prefix finds its plot scripts;
#   5. an out-of-tree consumer builds against the moved package with find_package(tacsim) and
#      its odometry matches the analytic answer.
# Installing a test build (TEST_DEFECTS, the tree's TACSIM_TEST_DEFECTS) must warn that it
# installs test hooks; no build installs the test-only core/test_defect.h.
# Inputs: -DBUILD_DIR -DSOURCE_DIR -DWORK -DCONSUMER_SRC -DCMAKE_GENERATOR_NAME -DTEST_DEFECTS
cmake_minimum_required(VERSION 3.16)
include(${CMAKE_CURRENT_LIST_DIR}/consumer_check.cmake)

function(expect_ok what result)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "${what} failed (exit ${result}):\n${ARGN}")
  endif()
endfunction()

file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
set(prefix "${WORK}/prefix")
set(moved "${WORK}/moved")

# 1. install
execute_process(COMMAND ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${prefix}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
expect_ok("cmake --install ${BUILD_DIR} --prefix ${prefix}" "${rc}" "${out}${err}")
if(TEST_DEFECTS AND NOT "${out}${err}" MATCHES "installs[ \n]+test[ \n]+hooks")
  message(FATAL_ERROR "installing a TACSIM_TEST_DEFECTS=ON tree did not warn:\n${out}${err}")
endif()
if(NOT TEST_DEFECTS AND "${out}${err}" MATCHES "installs[ \n]+test[ \n]+hooks")
  message(FATAL_ERROR "installing a tree without TACSIM_TEST_DEFECTS warned:\n${out}${err}")
endif()
if(EXISTS "${prefix}/include/tacsim/core/test_defect.h")
  message(FATAL_ERROR "the install holds the test-only core/test_defect.h")
endif()
foreach(file bin/tacsim share/tacsim/models/tactile_quad.xml share/tacsim/models/wall.xml
        share/tacsim/scripts/plot_common.py share/tacsim/scripts/plot_fig6_track_errors.py
        share/tacsim/scripts/plot_run.py share/tacsim/scripts/report_html.py
        share/tacsim/scenarios/examples/quick_line.yaml share/tacsim/scenarios/paper/set2_line_0deg.yaml
        include/tacsim/estimator/tactile_odometry.h include/tacsim/control/mixer.h
        include/tacsim/core/samples.h lib/cmake/tacsim/tacsimConfig.cmake
        lib/cmake/tacsim/tacsimConfigVersion.cmake lib/cmake/tacsim/tacsimTargets.cmake)
  if(NOT EXISTS "${prefix}/${file}")
    message(FATAL_ERROR "the install has no ${file} (prefix ${prefix})")
  endif()
endforeach()
file(GLOB_RECURSE leaked RELATIVE "${prefix}" "${prefix}/include/*mujoco*" "${prefix}/include/*yaml*")
if(leaked)
  message(FATAL_ERROR "the install's onboard headers include simulator headers: ${leaked}")
endif()

# no path of the source tree is compiled into the binary
file(STRINGS "${prefix}/bin/tacsim" source_paths REGEX "${SOURCE_DIR}/(models|scripts)")
if(source_paths)
  message(FATAL_ERROR "the installed tacsim holds source-tree paths: ${source_paths}")
endif()

# 2. the moved prefix runs a short scenario from its own models
file(RENAME "${prefix}" "${moved}")
set(marker "tacsim package test: models of the moved prefix")
file(APPEND "${moved}/share/tacsim/models/wall.xml" "<!-- ${marker} -->\n")
set(scenario "${moved}/share/tacsim/scenarios/examples/quick_line.yaml")
execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=TACSIM_MODEL_DIR --unset=TACSIM_SCRIPTS_DIR
                        "${moved}/bin/tacsim" run "${scenario}" --set duration_s=2 --out "${WORK}/run"
                WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
# a 2 s run ends before its mission: exit 4 (mission_outcome duration_elapsed) is its success
if(rc EQUAL 4)
  set(rc 0)
endif()
expect_ok("the moved tacsim run" "${rc}" "${out}${err}")
file(READ "${WORK}/run/model.xml" model)
string(FIND "${model}" "${marker}" at)
if(at LESS 0)
  message(FATAL_ERROR "the moved binary did not read the models of its prefix: "
                      "${WORK}/run/model.xml lacks the marker put into ${moved}/share/tacsim/models")
endif()

# 3. a lone copy: a clear error without TACSIM_MODEL_DIR, a run with it
file(COPY "${moved}/bin/tacsim" DESTINATION "${WORK}/lone")
execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=TACSIM_MODEL_DIR
                        "${WORK}/lone/tacsim" run "${scenario}" --set duration_s=1 --out "${WORK}/lone_run"
                WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "TACSIM_MODEL_DIR")
  message(FATAL_ERROR "a lone binary without models: want exit 2 and a message naming "
                      "TACSIM_MODEL_DIR, got exit ${rc}:\n${out}${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E env "TACSIM_MODEL_DIR=${moved}/share/tacsim/models"
                        "${WORK}/lone/tacsim" run "${scenario}" --set duration_s=1 --out "${WORK}/lone_run"
                WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 4)
  set(rc 0)  # a 1 s run: the mission cannot complete
endif()
expect_ok("a lone binary with TACSIM_MODEL_DIR" "${rc}" "${out}${err}")

# 4. the report finds the plot scripts of the moved prefix
execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=TACSIM_SCRIPTS_DIR
                        "${moved}/bin/tacsim" report "${WORK}/run"
                WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
expect_ok("the moved tacsim report" "${rc}" "${out}${err}")
if(err MATCHES "plot scripts not found")
  message(FATAL_ERROR "the moved tacsim report did not find its plot scripts:\n${err}")
endif()

# 5. an out-of-tree consumer of the moved package, which drives the installed flight stack with
# the samples of a whole simulated flight and must answer as the simulator's stack did
execute_process(COMMAND "${moved}/bin/tacsim" run "${scenario}" --flight-record --force
                        --out "${WORK}/recorded"
                WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
expect_ok("the moved tacsim run --flight-record" "${rc}" "${out}${err}")
build_and_run_consumer("${moved}" "${WORK}/consumer" "${WORK}/recorded/flight_record.txt")
