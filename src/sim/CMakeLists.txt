# tacsim_sim: the MuJoCo adapter, model builder, multi-rate loop, truth extraction and logging.
# The only library that touches MuJoCo.
add_library(tacsim_sim
  bare_step_timer.cc
  bearing_friction.cc
  estimator_defects.cc
  fault_physics.cc
  model_builder.cc
  mujoco_world.cc
  share_dir.cc
  simulation.cc
  truth_extractor.cc
  vehicle_plant.cc
  wall_clearance.cc)
target_link_libraries(tacsim_sim PUBLIC tacsim_scenario_types tacsim_onboard tacsim_sensors tacsim_faults tacsim_metrics mujoco::mujoco nlohmann_json::nlohmann_json)
tacsim_target_warnings(tacsim_sim)
