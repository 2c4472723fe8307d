# The installable package (README "Install"): install into a temporary prefix, move it, fly a
# short scenario with the moved binary, and build an out-of-tree consumer of find_package(tacsim).
add_test(NAME package.install_and_consume
  COMMAND ${CMAKE_COMMAND}
          -DBUILD_DIR=${PROJECT_BINARY_DIR}
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work
          -DCONSUMER_SRC=${CMAKE_CURRENT_SOURCE_DIR}/consumer
          "-DCMAKE_GENERATOR_NAME=${CMAKE_GENERATOR}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_package.cmake)
set_tests_properties(package.install_and_consume PROPERTIES LABELS integration TIMEOUT 300)
