add_library(tacsim_test_common INTERFACE)
target_include_directories(tacsim_test_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})

# every test folder with a CMakeLists.txt (tests/ mirrors src/); TACSIM_TEST_DIRS narrows the
# set for quick local builds, e.g. -DTACSIM_TEST_DIRS="sim;control"
set(TACSIM_TEST_DIRS "" CACHE STRING "Only these test folders (empty = all)")
file(GLOB _tacsim_test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(_dir IN LISTS _tacsim_test_dirs)
  get_filename_component(_name ${_dir} NAME)
  if(TACSIM_TEST_DIRS AND NOT _name IN_LIST TACSIM_TEST_DIRS)
    continue()
  endif()
  if(IS_DIRECTORY ${_dir} AND EXISTS ${_dir}/CMakeLists.txt)
    add_subdirectory(${_dir})
  endif()
endforeach()
