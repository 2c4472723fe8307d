# tacsim_faults: the scenario's fault schedule and per-tick fault draws (slip, tick loss, sample
# drop, encoder read failure, contact loss, sensor bias). MuJoCo-free: it hands the sensor models
# their SensorFaults and src/sim a PhysicsFaults to apply to the model.
tacsim_library(tacsim_faults tacsim_core tacsim_sensors)
