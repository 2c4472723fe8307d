# Warnings for tacsim's own targets only (never global flags, never value-changing FP flags).
function(tacsim_target_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -fno-fast-math)
  if(TACSIM_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# tacsim_library(name [PUBLIC_LINKS ...]): a static library of every .cc in the current folder
# (an interface library while the folder has only headers).
function(tacsim_library name)
  file(GLOB _sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
  if(_sources)
    add_library(${name} ${_sources})
    target_link_libraries(${name} PUBLIC ${ARGN})
    tacsim_target_warnings(${name})
  else()
    add_library(${name} INTERFACE)
    target_link_libraries(${name} INTERFACE ${ARGN})
  endif()
endfunction()
