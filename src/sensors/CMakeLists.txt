# tacsim_sensors: ground truth -> quantised, noisy, rate-limited samples. Eigen only.
tacsim_library(tacsim_sensors tacsim_core)
