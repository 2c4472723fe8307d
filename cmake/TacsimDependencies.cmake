# Third-party dependencies, all from Debian packages (scripts/setup installs them).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)  # Eigen3::Eigen
find_package(yaml-cpp REQUIRED)              # yaml-cpp (0.7: no namespace)
find_package(CLI11 REQUIRED)                 # CLI11::CLI11
find_package(nlohmann_json 3 REQUIRED)       # nlohmann_json::nlohmann_json
find_package(Threads REQUIRED)

# MuJoCo 2.2.2 (Debian): its config calls find_dependency(OpenGL), and its target lists
# /usr/include/libqhull_r, which exists only with libqhull-dev; drop include dirs that do not exist
# so that a machine without libqhull-dev still configures.
find_package(mujoco 2.2 REQUIRED)
get_target_property(_tacsim_mj_inc mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
set(_tacsim_mj_inc_ok "")
foreach(_dir IN LISTS _tacsim_mj_inc)
  if(EXISTS "${_dir}")
    list(APPEND _tacsim_mj_inc_ok "${_dir}")
  endif()
endforeach()
set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_tacsim_mj_inc_ok}")

if(TACSIM_BUILD_RENDER)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
  find_package(glfw3 3.3 REQUIRED)
  find_package(PNG REQUIRED)
endif()
