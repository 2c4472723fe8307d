# tacsim_sim: the MuJoCo adapter, model builder, multi-rate loop, truth extraction and logging.
# The only library that touches MuJoCo.
tacsim_library(tacsim_sim tacsim_scenario_types tacsim_onboard tacsim_sensors
               tacsim_faults tacsim_metrics mujoco::mujoco nlohmann_json::nlohmann_json)
