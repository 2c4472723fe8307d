# Golden change indication (label regression): each case of CASES runs and its metrics.json and
# down-sampled log must match tests/golden/<case>/ within tolerance (scripts/golden.py);
# scripts/update-golden rewrites them for review.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
set(_tacsim $<TARGET_FILE:tacsim>)
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/CASES _lines REGEX "^[^#]")
foreach(_line IN LISTS _lines)
  string(REGEX REPLACE "[ \t]+" ";" _fields "${_line}")
  list(GET _fields 0 _name)
  list(GET _fields 1 _scenario)
  list(GET _fields 2 _seed)
  add_test(NAME golden.${_name}
    COMMAND ${CMAKE_COMMAND} -DTACSIM=${_tacsim} -DPYTHON=${Python3_EXECUTABLE}
            -DSCRIPT=${PROJECT_SOURCE_DIR}/scripts/golden.py
            -DSCENARIO=${PROJECT_SOURCE_DIR}/${_scenario} -DSEED=${_seed}
            -DGOLDEN=${CMAKE_CURRENT_SOURCE_DIR}/${_name} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/${_name}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_golden.cmake)
  set_tests_properties(golden.${_name} PROPERTIES LABELS regression TIMEOUT 300)
endforeach()

# self-test: a 5 % trackball-constant error must move the short_line case beyond tolerance
# (a defect of the mutation check: test builds only, TACSIM_TEST_DEFECTS=ON)
if(TACSIM_TEST_DEFECTS)
  add_test(NAME golden.detects_a_broken_estimator
    COMMAND ${CMAKE_COMMAND} -DTACSIM=${_tacsim} -DPYTHON=${Python3_EXECUTABLE}
            -DSCRIPT=${PROJECT_SOURCE_DIR}/scripts/golden.py
            -DSCENARIO=${PROJECT_SOURCE_DIR}/tests/app/data/short_line.yaml -DSEED=1
            -DGOLDEN=${CMAKE_CURRENT_SOURCE_DIR}/short_line -DOUT=${CMAKE_CURRENT_BINARY_DIR}/broken
            -DBREAK=k_scale_5pct -P ${CMAKE_CURRENT_SOURCE_DIR}/check_golden.cmake)
  set_tests_properties(golden.detects_a_broken_estimator PROPERTIES LABELS regression TIMEOUT 300)
else()
  message(STATUS "tests/golden: golden.detects_a_broken_estimator not registered "
                 "(TACSIM_TEST_DEFECTS is OFF: no defect hooks)")
endif()
