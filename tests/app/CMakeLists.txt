# Command-line tests: the tacsim binary on small scenarios (integration label).
set(_tacsim $<TARGET_FILE:tacsim>)
set(_data ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(_out ${CMAKE_CURRENT_BINARY_DIR}/out)

# a short mission completes and writes the run folder of design.md
add_test(NAME app.run_writes_run_folder
  COMMAND ${CMAKE_COMMAND} -DTACSIM=${_tacsim} -DSCENARIO=${_data}/short_line.yaml
          -DOUT=${_out}/run_folder -P ${CMAKE_CURRENT_SOURCE_DIR}/check_run_folder.cmake)
# same scenario and seed twice: bit-identical log.csv
add_test(NAME app.run_is_deterministic
  COMMAND ${CMAKE_COMMAND} -DTACSIM=${_tacsim} -DSCENARIO=${_data}/short_line.yaml
          -DOUT=${_out}/determinism -P ${CMAKE_CURRENT_SOURCE_DIR}/check_determinism.cmake)
# bad input: exit status 2 and a message naming the problem
foreach(_case wall_intersects_start bad_rate missing_model unknown_key)
  add_test(NAME app.bad_input_${_case}
    COMMAND ${CMAKE_COMMAND} -DTACSIM=${_tacsim} -DSCENARIO=${_data}/bad_${_case}.yaml
            -DOUT=${_out}/bad_${_case} -DEXPECT_FILE=${_data}/bad_${_case}.expect
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_bad_input.cmake)
endforeach()
set_tests_properties(app.run_writes_run_folder app.run_is_deterministic
  PROPERTIES LABELS integration TIMEOUT 300)
foreach(_case wall_intersects_start bad_rate missing_model unknown_key)
  set_tests_properties(app.bad_input_${_case} PROPERTIES LABELS unit TIMEOUT 60)
endforeach()
