# The install layout, its mirror in the build tree, and the exported CMake package.
#
#   <prefix>/bin/tacsim
#   <prefix>/share/tacsim/{models,scripts,scenarios}   found by the binary from its own location
#   <prefix>/include/tacsim/{core,estimator,control,onboard}   the onboard headers (with the
#                                                        parameter headers generated from schemas)
#   <prefix>/lib/libtacsim_{core,estimator,control,onboard}.a
#   <prefix>/lib/cmake/tacsim/                          find_package(tacsim): tacsim::core,
#                                                        tacsim::estimator, tacsim::control,
#                                                        tacsim::onboard (the flight stack)
# With TACSIM_ONBOARD_ONLY only the onboard part (headers, libraries, package).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

if(NOT TACSIM_ONBOARD_ONLY)  # the simulator and its data
  # Build tree: <build>/share/tacsim mirrors the installed share folder, so build/src/app/tacsim
  # and the test binaries find the models and plot scripts the way an installed binary does
  # (sim/share_dir.h); copied at configure time, re-copied whenever a source file changes.
  set(TACSIM_STAGE_DIR "${PROJECT_BINARY_DIR}/share/tacsim")
  file(GLOB _tacsim_models CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/models/*.xml")
  file(GLOB _tacsim_plot_scripts CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/scripts/plot_*.py"
       "${PROJECT_SOURCE_DIR}/scripts/report_*.py")
  foreach(_file IN LISTS _tacsim_models)
    get_filename_component(_name "${_file}" NAME)
    configure_file("${_file}" "${TACSIM_STAGE_DIR}/models/${_name}" COPYONLY)
  endforeach()
  foreach(_file IN LISTS _tacsim_plot_scripts)
    get_filename_component(_name "${_file}" NAME)
    configure_file("${_file}" "${TACSIM_STAGE_DIR}/scripts/${_name}" COPYONLY)
  endforeach()

  # the share folder must sit at <bindir>/../share for the binary to find it
  if(NOT CMAKE_INSTALL_BINDIR STREQUAL "bin" OR NOT CMAKE_INSTALL_DATADIR STREQUAL "share")
    message(WARNING "tacsim finds its data at <bin>/../share/tacsim; CMAKE_INSTALL_BINDIR="
                    "${CMAKE_INSTALL_BINDIR} and CMAKE_INSTALL_DATADIR=${CMAKE_INSTALL_DATADIR} "
                    "need TACSIM_MODEL_DIR and TACSIM_SCRIPTS_DIR at run time")
  endif()

  install(TARGETS tacsim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(FILES ${_tacsim_models} "${PROJECT_SOURCE_DIR}/models/README.md"
          DESTINATION ${CMAKE_INSTALL_DATADIR}/tacsim/models)
  install(FILES ${_tacsim_plot_scripts} DESTINATION ${CMAKE_INSTALL_DATADIR}/tacsim/scripts)
  install(DIRECTORY "${PROJECT_SOURCE_DIR}/scenarios/"
          DESTINATION ${CMAKE_INSTALL_DATADIR}/tacsim/scenarios FILES_MATCHING PATTERN "*.yaml")
endif()

# The onboard libraries: what a companion computer links (Eigen only; no MuJoCo, yaml-cpp or GL,
# which tests/build_isolation and the package test check).
set(_tacsim_onboard tacsim_core tacsim_estimator tacsim_control tacsim_onboard)
set_target_properties(tacsim_core PROPERTIES EXPORT_NAME core)
set_target_properties(tacsim_estimator PROPERTIES EXPORT_NAME estimator)
set_target_properties(tacsim_control PROPERTIES EXPORT_NAME control)
# the mutation check's defect switch (core/test_defect.h) is a test-only header: never installed
# (package.onboard_only_build checks that no installed header names a test defect)
set_target_properties(tacsim_onboard PROPERTIES EXPORT_NAME onboard)
# the hand-written headers, and beside them the parameter headers generated from the folder's
# schemas (cmake/TacsimParams.cmake)
foreach(_dir core estimator control onboard)
  install(DIRECTORY "${PROJECT_SOURCE_DIR}/src/${_dir}/"
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/tacsim/${_dir} FILES_MATCHING PATTERN "*.h"
          PATTERN "test_defect.h" EXCLUDE)
  get_property(_generated GLOBAL PROPERTY TACSIM_GENERATED_HEADERS_${_dir})
  if(_generated)
    install(FILES ${_generated} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/tacsim/${_dir})
  endif()
endforeach()
install(TARGETS ${_tacsim_onboard} EXPORT tacsimTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/tacsim)
set(TACSIM_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/tacsim)
install(EXPORT tacsimTargets NAMESPACE tacsim:: DESTINATION ${TACSIM_CMAKE_DIR})
configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/tacsimConfig.cmake.in"
                              "${PROJECT_BINARY_DIR}/tacsimConfig.cmake"
                              INSTALL_DESTINATION ${TACSIM_CMAKE_DIR})
write_basic_package_version_file("${PROJECT_BINARY_DIR}/tacsimConfigVersion.cmake"
                                 COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/tacsimConfig.cmake"
              "${PROJECT_BINARY_DIR}/tacsimConfigVersion.cmake"
        DESTINATION ${TACSIM_CMAKE_DIR})

# a test build (TACSIM_TEST_DEFECTS=ON, e.g. build/ from scripts/setup) holds the mutation
# check's defect hooks in its binaries and libraries: say so whenever it is installed (last, after
# the list of installed files)
if(TACSIM_TEST_DEFECTS)
  install(CODE "message(WARNING \"tacsim: this tree was configured with TACSIM_TEST_DEFECTS=ON \"
    \"and installs test hooks: the binary and libraries hold the mutation check's deliberate \"
    \"defects, switched by the TACSIM_TEST_DEFECT environment variable. Ship a tree \"
    \"configured without that option.\")")
endif()
