# tacsim_metrics: run logs (in memory and CSV), the paper's error metrics, the estimator replay,
# calibration and report tables, the real-flight CSV and rosbag2 readers. No MuJoCo, so any run -
# or a replayed real flight - can be scored.
tacsim_library(tacsim_metrics tacsim_core tacsim_onboard tacsim_sensors tacsim_rosbag
               nlohmann_json::nlohmann_json)
