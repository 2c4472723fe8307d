# The mutation check (scripts/mutation-check): the defect catalogue's lister, and a ctest that
# keeps the catalogue from rotting: every named test exists, and a few defects with fast named
# tests are injected and killed. Only in a test build (TACSIM_TEST_DEFECTS=ON, as scripts/setup
# configures build/): without the option no defect can be injected.
if(NOT TACSIM_TEST_DEFECTS)
  message(STATUS "tests/mutation: not registered (TACSIM_TEST_DEFECTS is OFF: no defect hooks)")
  return()
endif()
add_executable(list_test_defects list_test_defects.cc)
target_link_libraries(list_test_defects PRIVATE tacsim_core)
tacsim_target_warnings(list_test_defects)

add_test(NAME mutation.catalogue_names_existing_tests
  COMMAND ${PROJECT_SOURCE_DIR}/scripts/mutation-check --build ${CMAKE_BINARY_DIR} --names-only)
add_test(NAME mutation.fast_subset_is_killed
  COMMAND ${PROJECT_SOURCE_DIR}/scripts/mutation-check --build ${CMAKE_BINARY_DIR} --quick --jobs 1
          --log ${CMAKE_CURRENT_BINARY_DIR}/fast_subset
          --only median_window_ignored,trackball_axes_swapped,distance_pid_sign,coverage_threshold_2p5mm,sample_drop_effect_disabled)
set_tests_properties(mutation.catalogue_names_existing_tests mutation.fast_subset_is_killed
  PROPERTIES LABELS integration TIMEOUT 300)
