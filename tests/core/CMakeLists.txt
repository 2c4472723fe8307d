# core: rotations, time and rates, random streams, end-effector kinematics
tacsim_add_test(NAME core_unit_tests
  SOURCES rotation_test.cc time_test.cc rng_test.cc kinematics_test.cc test_defect_test.cc
          param_rules_test.cc
    vehicle_outline_test.cc
  LIBS tacsim_core
  LABELS unit)
