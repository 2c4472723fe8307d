name: missing_model
physics:
  model_dir: /nonexistent/models
