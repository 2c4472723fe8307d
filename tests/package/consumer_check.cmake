# build_and_run_consumer(PREFIX WORK [FLIGHT_RECORD]): configures tests/package/consumer against
# the tacsim package installed in PREFIX (find_package(tacsim) through CMAKE_PREFIX_PATH), builds
# it in WORK and runs it; with FLIGHT_RECORD (tacsim run --flight-record) the installed stack
# must reproduce that flight bit for bit. FATAL_ERROR naming the step that failed. Needs
# CONSUMER_SRC and CMAKE_GENERATOR_NAME.
function(build_and_run_consumer prefix work)
  execute_process(COMMAND ${CMAKE_COMMAND} -S "${CONSUMER_SRC}" -B "${work}"
                          -G "${CMAKE_GENERATOR_NAME}" -DCMAKE_BUILD_TYPE=Release
                          "-DCMAKE_PREFIX_PATH=${prefix}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "configuring the consumer with find_package(tacsim) in ${prefix} "
                        "failed:\n${out}${err}")
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} --build "${work}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "building the consumer against ${prefix} failed:\n${out}${err}")
  endif()
  execute_process(COMMAND "${work}/odometry_consumer"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the consumer's odometry check failed (exit ${rc}):\n${out}${err}")
  endif()
  message(STATUS "${out}")
  execute_process(COMMAND "${work}/companion_node"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the companion node's flight-stack check failed (exit ${rc}):\n${out}${err}")
  endif()
  message(STATUS "${out}")
  if(ARGC GREATER 2)
    execute_process(COMMAND "${work}/flight_replay" "${ARGV2}"
                    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "the installed flight stack did not reproduce the recorded flight "
                          "${ARGV2} (exit ${rc}):\n${out}${err}")
    endif()
    message(STATUS "${out}")
  endif()
endfunction()
