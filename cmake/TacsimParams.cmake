# The parameter headers: each parameter section of a scenario is declared once, in a schema beside
# where its header used to be (src/FOLDER/NAME.yaml: per field its key, type, default and doc;
# the format is at the top of tools/param_gen/param_gen.cc). At build time tacsim_param_gen
# writes the header, a struct with its defaults and its Serialize list of Visit calls
# (core/serialize.h), into <build>/generated/FOLDER/NAME.h; that folder is on the include path of
# every target (through tacsim_core), so the code includes it as "FOLDER/NAME.h". The onboard
# folders' headers are installed beside their hand-written ones (cmake/TacsimInstall.cmake).
#
#   tacsim_param_headers(<target> <schema.yaml>...)   in src/FOLDER/CMakeLists.txt: the schemas
#                                                     named one by one, no glob
set(TACSIM_GENERATED_DIR "${PROJECT_BINARY_DIR}/generated")
add_subdirectory("${PROJECT_SOURCE_DIR}/tools/param_gen" "${PROJECT_BINARY_DIR}/tools/param_gen")

function(tacsim_param_headers target)
  file(RELATIVE_PATH _folder "${PROJECT_SOURCE_DIR}/src" "${CMAKE_CURRENT_SOURCE_DIR}")
  set(_headers)
  set(_stamps)
  foreach(_schema IN LISTS ARGN)
    get_filename_component(_stem "${_schema}" NAME_WE)
    set(_header "${TACSIM_GENERATED_DIR}/${_folder}/${_stem}.h")
    # the generator rewrites the header only when its text changes (a rebuilt generator or an
    # edited comment recompiles nothing); the stamp records that it ran
    add_custom_command(
      OUTPUT "${_header}.stamp"
      BYPRODUCTS "${_header}"
      COMMAND ${CMAKE_COMMAND} -E make_directory "${TACSIM_GENERATED_DIR}/${_folder}"
      COMMAND tacsim_param_gen "${CMAKE_CURRENT_SOURCE_DIR}/${_schema}" "${_header}"
              "src/${_folder}/${_schema}"
      COMMAND ${CMAKE_COMMAND} -E touch "${_header}.stamp"
      DEPENDS tacsim_param_gen "${CMAKE_CURRENT_SOURCE_DIR}/${_schema}"
      COMMENT "Generating ${_folder}/${_stem}.h from src/${_folder}/${_schema}"
      VERBATIM)
    list(APPEND _headers "${_header}")
    list(APPEND _stamps "${_header}.stamp")
  endforeach()
  add_custom_target(${target}_param_headers DEPENDS ${_stamps})
  add_dependencies(${target} ${target}_param_headers)
  set_property(GLOBAL APPEND PROPERTY TACSIM_GENERATED_HEADERS_${_folder} ${_headers})
endfunction()
