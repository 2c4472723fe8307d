# `tacsim sweep` end to end (integration label): tests/sweep/check_sweep.sh MODE (mcap: --mcap)
set(_data ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(_out ${CMAKE_CURRENT_BINARY_DIR}/out)
foreach(_mode end_to_end resume shards bad_axis mcap)
  add_test(NAME sweep.${_mode}
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_sweep.sh $<TARGET_FILE:tacsim> ${_data}
            ${_out}/${_mode} ${_mode})
  set_tests_properties(sweep.${_mode} PROPERTIES LABELS integration TIMEOUT 300)
endforeach()
