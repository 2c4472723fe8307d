# tacsim_core: time, frames and rotations, RNG streams, sample structs, kinematics. Eigen only.
add_library(tacsim_core kinematics.cc rotation.cc test_defect.cc)
# src/ in the build; the installed package adds include/tacsim (cmake/TacsimInstall.cmake)
target_include_directories(tacsim_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
target_link_libraries(tacsim_core PUBLIC Eigen3::Eigen)
tacsim_target_warnings(tacsim_core)
