# valid YAML, but the model folder does not exist: `tacsim run` exits 2 before it writes
# metrics.json, so the batch records run_failure.json
name: no_model
seed: 41
trials: 1
duration_s: 35
physics: {model_dir: /nonexistent/models}
