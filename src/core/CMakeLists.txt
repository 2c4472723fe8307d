# tacsim_core: time, frames and rotations, RNG streams, sample structs, kinematics, the
# parameter rules (param_rules.h) and number text. Eigen only.
add_library(tacsim_core kinematics.cc number_text.cc param_rules.cc rotation.cc
            vehicle_outline.cc)
# the mutation check's defect catalogue and its environment switch: test builds only (the option
# TACSIM_TEST_DEFECTS, top-level CMakeLists.txt); the shipped library reads no environment
if(TACSIM_TEST_DEFECTS)
  target_sources(tacsim_core PRIVATE test_defect.cc)
endif()
# src/ in the build; the installed package adds include/tacsim (cmake/TacsimInstall.cmake)
# src/ and the generated parameter headers (cmake/TacsimParams.cmake), for every target
target_include_directories(tacsim_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
                                              $<BUILD_INTERFACE:${TACSIM_GENERATED_DIR}>)
target_link_libraries(tacsim_core PUBLIC Eigen3::Eigen)
tacsim_target_warnings(tacsim_core)
