# Third-party dependencies, all from Debian packages (scripts/setup installs them).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)  # Eigen3::Eigen
find_package(yaml-cpp REQUIRED)              # yaml-cpp (0.7: no namespace)
find_package(CLI11 REQUIRED)                 # CLI11::CLI11
find_package(nlohmann_json 3 REQUIRED)       # nlohmann_json::nlohmann_json
find_package(Threads REQUIRED)

# rosbag2 bags (src/rosbag): SQLite 3 for .db3 files, zstd and LZ4 for compressed MCAP chunks,
# zlib's crc32 for MCAP's CRCs (Debian libsqlite3-dev, libzstd-dev, liblz4-dev, zlib1g-dev;
# scripts/setup installs them)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TACSIM_SQLITE3 QUIET IMPORTED_TARGET sqlite3)
pkg_check_modules(TACSIM_ZSTD QUIET IMPORTED_TARGET libzstd)
pkg_check_modules(TACSIM_LZ4 QUIET IMPORTED_TARGET liblz4)
pkg_check_modules(TACSIM_ZLIB QUIET IMPORTED_TARGET zlib)
foreach(_pair "SQLITE3;sqlite3;libsqlite3-dev" "ZSTD;libzstd;libzstd-dev" "LZ4;liblz4;liblz4-dev"
        "ZLIB;zlib;zlib1g-dev")
  list(GET _pair 0 _var)
  list(GET _pair 1 _module)
  list(GET _pair 2 _package)
  if(NOT TACSIM_${_var}_FOUND)
    message(FATAL_ERROR "pkg-config module ${_module} not found (the rosbag2 reader needs it): "
                        "apt install ${_package} (scripts/setup --no-build installs every package)")
  endif()
endforeach()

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
