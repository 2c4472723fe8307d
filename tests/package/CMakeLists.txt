# The installable package (docs/install.md): install into a temporary prefix, move it, fly a
# short scenario with the moved binary, and build an out-of-tree consumer of find_package(tacsim).
# Not in a sanitizer build: its installed libraries need the sanitizer runtimes the plain consumer
# does not link (the package is tested by the regular build, scripts/test).
if(TACSIM_SANITIZE)
  message(STATUS "tests/package: skipped in the sanitizer build (TACSIM_SANITIZE)")
  return()
endif()
add_test(NAME package.install_and_consume
  COMMAND ${CMAKE_COMMAND}
          -DBUILD_DIR=${PROJECT_BINARY_DIR}
          -DTEST_DEFECTS=${TACSIM_TEST_DEFECTS}
          -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work
          -DCONSUMER_SRC=${CMAKE_CURRENT_SOURCE_DIR}/consumer
          "-DCMAKE_GENERATOR_NAME=${CMAKE_GENERATOR}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_package.cmake)
set_tests_properties(package.install_and_consume PROPERTIES LABELS integration TIMEOUT 300)
# the companion-computer build (TACSIM_ONBOARD_ONLY): no MuJoCo, yaml-cpp or GL can be found,
# the onboard libraries still build, install and serve the same consumer; built with the default
# options, the install must hold no test hook (no getenv, no test defect in a header)
add_test(NAME package.onboard_only_build
  COMMAND ${CMAKE_COMMAND}
          -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DNM=${CMAKE_NM}
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/onboard_only
          -DTACSIM_BIN=$<TARGET_FILE:tacsim>
          -DRECORD_SCENARIO=${PROJECT_SOURCE_DIR}/scenarios/faults/contact_loss_tactile.yaml
          -DCONSUMER_SRC=${CMAKE_CURRENT_SOURCE_DIR}/consumer
          "-DCMAKE_GENERATOR_NAME=${CMAKE_GENERATOR}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_onboard_only.cmake)
set_tests_properties(package.onboard_only_build PROPERTIES LABELS integration TIMEOUT 600)
