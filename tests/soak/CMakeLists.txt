# Envelope soak (label soak): 40 nominal and 20 contact-loss draws from the declared operating
# envelope (tacsim envelope) flown as one batch; scripts/soak --check fails unless the envelope's
# targets hold (nominal >= 98 % completed and >= 95 % with coverage >= 90 %, contact loss >= 95 %
# completed, no failed run). About 1-2 min on 2 cores.
add_test(NAME soak.envelope_draws_complete
  COMMAND ${CMAKE_COMMAND} -E env TACSIM=$<TARGET_FILE:tacsim>
          bash ${PROJECT_SOURCE_DIR}/scripts/soak --nominal 40 --contact-loss 20 --seed 1
          --out ${CMAKE_CURRENT_BINARY_DIR}/out -j 2 --check)
set_tests_properties(soak.envelope_draws_complete PROPERTIES LABELS soak TIMEOUT 900
  RUN_SERIAL TRUE)
# The approach over spring stiffness x wall yaw (the coarse version of
# scenarios/sweeps/approach_stiffness_yaw.yaml): every point completes, no approach turn flies a
# rotor into the wall. About 20 s on 2 cores.
add_test(NAME soak.approach_map_completes
  COMMAND bash -c "rm -rf ${CMAKE_CURRENT_BINARY_DIR}/approach_map && $<TARGET_FILE:tacsim> sweep ${CMAKE_CURRENT_SOURCE_DIR}/approach_map_coarse.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/approach_map -j 2 --quiet --no-plots && python3 ${CMAKE_CURRENT_SOURCE_DIR}/every_point_completes.py ${CMAKE_CURRENT_BINARY_DIR}/approach_map")
set_tests_properties(soak.approach_map_completes PROPERTIES LABELS soak TIMEOUT 600
  RUN_SERIAL TRUE)
