# check_no_test_hooks(PREFIX): the installed onboard package of a default build (no
# TACSIM_TEST_DEFECTS) holds no test hook: its libraries reference no getenv or secure_getenv
# (nm), and no installed header or package file names a test defect. FATAL_ERROR on a hook, and
# also when the checks could not look (no libraries, nm finding none of the libraries' own
# symbols, no headers), so the check cannot pass by seeing nothing. Needs NM (the nm program).
function(check_no_test_hooks prefix)
  if(NOT NM)
    find_program(NM nm)
  endif()
  if(NOT NM)
    message(FATAL_ERROR "no nm to inspect the installed libraries with")
  endif()
  # every installed tacsim library (at least the three onboard ones), each with the namespace of
  # its own functions (core's are tacsim::Ry and the like)
  file(GLOB_RECURSE libs "${prefix}/lib*/libtacsim_*.a" "${prefix}/lib*/libtacsim_*.so")
  foreach(name core estimator control)
    if(NOT libs MATCHES "libtacsim_${name}\\.")
      message(FATAL_ERROR "no installed libtacsim_${name} under ${prefix}")
    endif()
  endforeach()
  foreach(lib IN LISTS libs)
    string(REGEX REPLACE ".*/libtacsim_([a-z_]+)\\..*" "\\1" name "${lib}")
    set(namespace "tacsim::${name}::")
    if(name STREQUAL "core")
      set(namespace "tacsim::")
    endif()
    execute_process(COMMAND ${NM} -C "${lib}" RESULT_VARIABLE rc OUTPUT_VARIABLE symbols
                    ERROR_VARIABLE err)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "${NM} -C ${lib} failed (${rc}): ${err}")
    endif()
    # the library's own code must be seen first: a symbol defined (T) in its namespace
    if(NOT symbols MATCHES "[\n ]T ${namespace}")
      message(FATAL_ERROR "${NM} finds no defined ${namespace} function in ${lib}: the check "
                          "cannot see the library's symbols:\n${symbols}")
    endif()
    if(symbols MATCHES "[^\n]*(secure_getenv|getenv)[^\n]*")
      message(FATAL_ERROR "${lib} references the environment ('${CMAKE_MATCH_0}'): a test hook "
                          "(core/test_defect.cc, TACSIM_TEST_DEFECTS) or another getenv is "
                          "compiled into a shipped library")
    endif()
    message(STATUS "no getenv in ${lib}")
  endforeach()

  file(GLOB_RECURSE headers "${prefix}/include/*")
  list(LENGTH headers n)
  if(NOT EXISTS "${prefix}/include/tacsim/estimator/tactile_odometry.h" OR n LESS 5)
    message(FATAL_ERROR "the installed headers under ${prefix}/include are missing (${n} found)")
  endif()
  file(GLOB_RECURSE package_files "${prefix}/lib*/cmake/tacsim/*")
  foreach(file IN LISTS headers package_files)
    if(file MATCHES "test_defect")
      message(FATAL_ERROR "installed: ${file} (the mutation check's test-only switch)")
    endif()
    file(STRINGS "${file}" hits REGEX "TestDefect|TACSIM_TEST_DEFECT|test_defect")
    if(hits)
      message(FATAL_ERROR "${file} names a test defect: ${hits}")
    endif()
  endforeach()
  message(STATUS "no test defect named in the ${n} installed headers")
endfunction()
