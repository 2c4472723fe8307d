# tacsim_campaign: campaigns of runs without the command line. The run folder contract and its
# atomic writes, the batch plan (scenarios x trials, shards), the manifest and resume checks, the
# pool of `tacsim run` child processes and the claims that let several runners share a folder,
# the merge of shards, the sweep expansion and results, and the summary through the report
# writer. The `tacsim` commands (src/app) are a thin layer on it.
add_library(tacsim_campaign STATIC
  batch_execute.cc
  batch_manifest.cc
  batch_merge.cc
  batch_plan.cc
  batch_runner.cc
  batch_summary.cc
  exit_status.cc
  plot_runner.cc
  plot_session.cc
  progress.cc
  report_pages.cc
  report_writer.cc
  run_claim.cc
  run_folder.cc
  run_inputs.cc
  run_outcome.cc
  sweep_plan.cc
  sweep_results.cc)
target_link_libraries(tacsim_campaign PUBLIC tacsim_sim tacsim_scenario tacsim_metrics
                      nlohmann_json::nlohmann_json)
tacsim_target_warnings(tacsim_campaign)
