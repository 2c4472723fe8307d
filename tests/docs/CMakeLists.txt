# The documentation: self-contained (no document outside the repository, no issue numbers), every
# relative link resolves, the README short; and every tacsim command in the README works.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME docs.self_contained_and_linked
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_docs.py ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.self_contained_and_linked PROPERTIES LABELS unit TIMEOUT 60)
# the tour renders a video and flies the paper campaign: in the regular build only (the sanitizer
# build has no rendering, and scripts/test runs the same commands on the regular binary)
if(NOT TACSIM_BUILD_RENDER OR TACSIM_SANITIZE)
  message(STATUS "tests/docs: docs.readme_tour_commands_work not registered (no rendering or a "
                 "sanitizer build)")
  return()
endif()
add_test(NAME docs.readme_tour_commands_work
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_readme_tour.py
          ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/tour)
set_tests_properties(docs.readme_tour_commands_work PROPERTIES LABELS integration TIMEOUT 900
                     RUN_SERIAL TRUE)
