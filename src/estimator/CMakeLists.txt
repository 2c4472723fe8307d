# tacsim_estimator: the onboard tactile odometry (paper section III). Depends on tacsim_core and
# Eigen only: no MuJoCo, no yaml-cpp, no GL, no file I/O (checked by tests/build_isolation).
tacsim_library(tacsim_estimator tacsim_core)
