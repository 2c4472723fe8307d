# bad input gives exit status 2 and exactly the expected message: EXPECT_FILE holds the whole
# `file:line:col: key: message` line the program prints, with the file relative to the
# scenario's folder; stderr must hold that line, complete, as one line of its own
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${TACSIM} run ${SCENARIO} --out ${OUT} RESULT_VARIABLE rc
                OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2)
  message(FATAL_ERROR "expected exit status 2, got ${rc}: ${out}${err}")
endif()
# file(READ), not file(STRINGS): a message may hold a ';', which a CMake list would split
file(READ ${EXPECT_FILE} expected)
string(REGEX REPLACE "\n+$" "" expected "${expected}")
if(expected STREQUAL "" OR expected MATCHES "\n")
  message(FATAL_ERROR "${EXPECT_FILE}: want exactly one expected line")
endif()
get_filename_component(dir ${SCENARIO} DIRECTORY)
set(expected_line "${dir}/${expected}")
string(FIND "\n${err}\n" "\n${expected_line}\n" at)
if(at EQUAL -1)
  message(FATAL_ERROR "stderr lacks the exact line\n  ${expected_line}\ngot:\n${err}")
endif()
