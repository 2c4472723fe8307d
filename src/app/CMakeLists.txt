# the `tacsim` command line: one cmd_*.cc per subcommand on the campaign library (src/campaign)
add_executable(tacsim
  band_line.cc
  cmd_bag.cc
  cmd_batch.cc
  cmd_bench.cc
  cmd_calibrate.cc
  cmd_check.cc
  cmd_envelope.cc
  cmd_export.cc
  cmd_keys.cc
  cmd_merge.cc
  cmd_render.cc
  cmd_replay.cc
  cmd_report.cc
  cmd_run.cc
  cmd_sweep.cc
  cmd_view.cc
  commands.cc
  main.cc
  pooled_check.cc
  render_common.cc
  run_mcap_export.cc
  run_video.cc
  runner_options.cc
  test_switches.cc)
target_link_libraries(tacsim PRIVATE tacsim_campaign tacsim_sim tacsim_scenario tacsim_metrics tacsim_rosbag
                      CLI11::CLI11)
tacsim_target_warnings(tacsim)
# render, view and run --video; without it those commands say "built without rendering", exit 3
if(TACSIM_BUILD_RENDER)
  target_link_libraries(tacsim PRIVATE tacsim_render)
  target_compile_definitions(tacsim PRIVATE TACSIM_HAVE_RENDER=1)
else()
  target_compile_definitions(tacsim PRIVATE TACSIM_HAVE_RENDER=0)
endif()
