# tacsim_add_test(NAME name SOURCES a.cc ... LIBS lib ... LABELS unit|integration|regression)
# One GoogleTest binary per call; every test case is registered with ctest under its label.
find_package(GTest REQUIRED)
include(GoogleTest)

function(tacsim_add_test)
  cmake_parse_arguments(T "" "NAME;TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} tacsim_test_common GTest::gtest_main GTest::gmock)
  target_compile_definitions(${T_NAME} PRIVATE TACSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  tacsim_target_warnings(${T_NAME})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  gtest_discover_tests(${T_NAME}
    TEST_PREFIX "${T_NAME}."
    PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT}
    DISCOVERY_TIMEOUT 60)
endfunction()
