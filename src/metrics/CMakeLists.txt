# tacsim_metrics: run logs (in memory and CSV), the paper's error metrics, the estimator replay,
# calibration and report tables, the real-flight CSV and rosbag2 readers. No MuJoCo, so any run -
# or a replayed real flight - can be scored.
add_library(tacsim_metrics
  batch_expect_check.cc
  calibration.cc
  contact_phase.cc
  contact_truth.cc
  coverage.cc
  expect_check.cc
  feedback_score.cc
  flight_bag.cc
  flight_bag_export.cc
  flight_csv.cc
  flight_samples.cc
  foxglove_schemas.cc
  metrics_json.cc
  phase_samples.cc
  replay.cc
  report.cc
  report_figures.cc
  run_figures.cc
  run_log.cc
  run_mcap.cc
  run_metrics.cc
  run_scene.cc
  slip_scoring.cc
  statistics.cc
  track_errors.cc
  tum.cc)
target_link_libraries(tacsim_metrics PUBLIC tacsim_core tacsim_onboard tacsim_sensors tacsim_rosbag nlohmann_json::nlohmann_json)
tacsim_target_warnings(tacsim_metrics)
