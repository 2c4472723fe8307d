# tacsim_control: mission, wall following and the PX4-like flight controller (paper section IV).
# Depends on tacsim_core and Eigen only (checked by tests/build_isolation).
tacsim_library(tacsim_control tacsim_core)
