set(forbidden "mujoco/" "yaml-cpp/" "/GL/" "GLFW/" "/fstream" "/filesystem" "/iostream")
file(GLOB sources ${SRC}/estimator/*.cc ${SRC}/control/*.cc ${SRC}/core/*.cc ${SRC}/onboard/*.cc)
if(NOT sources)
  message(FATAL_ERROR "no onboard sources found under ${SRC}")
endif()
# preprocessed as in a test build (TACSIM_TEST_DEFECTS): the defect hooks' includes are a superset
# of the shipped build's, and core/test_defect.cc compiles only there
foreach(source IN LISTS sources)
  execute_process(COMMAND ${CXX} -std=c++17 -M -DTACSIM_TEST_DEFECTS=1 -I${SRC} -I${GENERATED}
                          -isystem ${EIGEN_INC} ${source}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE deps ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${source} does not preprocess with only src/, the generated parameter "
                        "headers and Eigen: ${err}")
  endif()
  foreach(pattern IN LISTS forbidden)
    string(FIND "${deps}" "${pattern}" at)
    if(NOT at EQUAL -1)
      message(FATAL_ERROR "${source} pulls in a forbidden header matching '${pattern}'")
    endif()
  endforeach()
endforeach()
# onboard code reaches the environment only through the mutation check's defect switch
# (src/core/test_defect.*: one variable, read once, and compiled only with TACSIM_TEST_DEFECTS);
# any other test switch or getenv belongs to src/sim or src/app
file(GLOB onboard_files ${SRC}/estimator/* ${SRC}/control/* ${SRC}/core/* ${SRC}/onboard/*)
# (core/CMakeLists.txt names the option only to compile core/test_defect.cc in test builds)
list(FILTER onboard_files EXCLUDE REGEX "/core/(test_defect\\.(h|cc)|CMakeLists\\.txt)$")
foreach(file IN LISTS onboard_files)
  file(STRINGS "${file}" test_only REGEX "[Ss]abotage|TACSIM_TEST_|getenv")
  if(test_only)
    message(FATAL_ERROR "${file} holds a test-only switch (use core/test_defect.h, or move it "
                        "to src/sim or src/app): ${test_only}")
  endif()
endforeach()
string(REPLACE "|" ";" links "${LINKS}")
foreach(link IN LISTS links)
  if(NOT link MATCHES "^(tacsim_core|Eigen3::Eigen)$")
    message(FATAL_ERROR "an onboard library links '${link}' (only tacsim_core and Eigen allowed)")
  endif()
endforeach()
# the flight stack composes the two onboard libraries and nothing else
string(REPLACE "|" ";" stack_links "${STACK_LINKS}")
if(NOT stack_links)
  message(FATAL_ERROR "no link list of tacsim_onboard given")
endif()
foreach(link IN LISTS stack_links)
  if(NOT link MATCHES "^(tacsim_estimator|tacsim_control)$")
    message(FATAL_ERROR "the flight stack links '${link}' (only tacsim_estimator and "
                        "tacsim_control allowed)")
  endif()
endforeach()
list(LENGTH sources n)
message(STATUS "build isolation: ${n} onboard sources clean")
