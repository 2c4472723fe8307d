# Regression suite (label regression): the paper sets (nominal, short trials) and the fault
# scenarios meet their expect: bands, and the bands catch a broken estimator.
set(_tacsim $<TARGET_FILE:tacsim>)
set(_scenarios ${CMAKE_CURRENT_SOURCE_DIR}/scenarios)
set(_out ${CMAKE_CURRENT_BINARY_DIR}/out)
set(_check ${CMAKE_CURRENT_SOURCE_DIR}/check_bands.cmake)

file(GLOB _nominal ${_scenarios}/paper_set*_nominal.yaml)
string(REPLACE ";" "," _nominal "${_nominal}")
add_test(NAME regression.paper_sets_nominal_meet_bands
  COMMAND ${CMAKE_COMMAND} -DTACSIM=${_tacsim} "-DSCENARIOS=${_nominal}" -DOUT=${_out}/nominal
          -DEXPECT=pass -P ${_check})

# contact-based flight control: the nominal sets 2, 4 and 5 flown on the tactile
# feedback with motion capture dropped from the first contact
file(GLOB _tactile ${_scenarios}/tactile_set*.yaml)
string(REPLACE ";" "," _tactile "${_tactile}")
add_test(NAME regression.tactile_feedback_sets_meet_bands
  COMMAND ${CMAKE_COMMAND} -DTACSIM=${_tacsim} "-DSCENARIOS=${_tactile}" -DOUT=${_out}/tactile
          -DEXPECT=pass -P ${_check})

file(GLOB _faults ${PROJECT_SOURCE_DIR}/scenarios/faults/*.yaml)
string(REPLACE ";" "," _faults "${_faults}")
add_test(NAME regression.fault_scenarios_degrade_as_documented
  COMMAND ${CMAKE_COMMAND} -DTACSIM=${_tacsim} "-DSCENARIOS=${_faults}" -DOUT=${_out}/faults
          -DEXPECT=pass -P ${_check})

# the suite's self-test: each deliberate estimator defect must fail the nominal bands (sets 2
# and 4: aligned, one of them through a 10 deg alignment); the defects exist only in a test build
# (TACSIM_TEST_DEFECTS=ON)
set(_broken "")
if(TACSIM_TEST_DEFECTS)
  set(_subset ${_scenarios}/paper_set2_nominal.yaml,${_scenarios}/paper_set4_nominal.yaml)
  foreach(_case "theta_sign;yaw_error_deg" "k_scale_5pct;on_track_pct" "phi_offset_2deg;off_track_pct")
    list(GET _case 0 _break)
    list(GET _case 1 _metric)
    add_test(NAME regression.catches_defect_${_break}
      COMMAND ${CMAKE_COMMAND} -DTACSIM=${_tacsim} "-DSCENARIOS=${_subset}"
              -DOUT=${_out}/broken_${_break} -DEXPECT=fail -DBREAK=${_break} -DMUST_FAIL=${_metric}
              -P ${_check})
    list(APPEND _broken regression.catches_defect_${_break})
  endforeach()
  # the defect sizes the paper calibrates away (2 % in k, 1 deg of heading) are smaller than the
  # per-run bands' spread: each must fail the pooled expect_batch: bands of sets 2 and 4 by a clear
  # margin, 0.3 point (the closest of 20 measured batches missed by 0.38, README)
  foreach(_case "k_off_2pct;on_track_pct@" "heading_offset_1deg;off_track_pct@")
    list(GET _case 0 _break)
    list(GET _case 1 _metric)
    add_test(NAME regression.catches_defect_${_break}
      COMMAND ${CMAKE_COMMAND} -DTACSIM=${_tacsim} "-DSCENARIOS=${_subset}"
              -DOUT=${_out}/broken_${_break} -DEXPECT=fail_pooled -DBREAK=${_break}
              -DMUST_FAIL=${_metric} -DMARGIN=0.3 -P ${_check})
    list(APPEND _broken regression.catches_defect_${_break})
  endforeach()
else()
  message(STATUS "tests/regression: regression.catches_defect_* not registered "
                 "(TACSIM_TEST_DEFECTS is OFF: no defect hooks)")
endif()

# the paper campaign with its slip schedule: the functional-window fit finds the trackball scale
# and sets 2-5 keep the paper's coverage (docs/results/paper-campaign.md "What was tuned to what")
add_test(NAME regression.paper_campaign_functional_calibration_and_coverage
  COMMAND ${CMAKE_COMMAND} -DTACSIM=${_tacsim} "-DSCENARIOS=${PROJECT_SOURCE_DIR}/scenarios/paper"
          -DOUT=${_out}/paper_campaign -DDOC_TABLE=${PROJECT_SOURCE_DIR}/docs/results/paper-campaign.md
          -DREADME=${PROJECT_SOURCE_DIR}/docs/results/paper-campaign.md
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_paper_campaign.cmake)
set_tests_properties(regression.paper_campaign_functional_calibration_and_coverage
  PROPERTIES LABELS regression TIMEOUT 600 PROCESSORS 2)

# on the X19-only slip flights the dual-ball fusion shrinks the calibrated on-track p90
# (against the contact-point truth) at least 5x against the paper's estimator on the same seeds
add_test(NAME regression.dual_ball_beats_the_paper_estimator_on_slip
  COMMAND ${CMAKE_COMMAND} -DTACSIM=${_tacsim}
          "-DSCENARIOS=${PROJECT_SOURCE_DIR}/scenarios/dual_ball" -DOUT=${_out}/dual_ball
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_dual_ball.cmake)
set_tests_properties(regression.dual_ball_beats_the_paper_estimator_on_slip
  PROPERTIES LABELS regression TIMEOUT 600 PROCESSORS 2)

set_tests_properties(regression.paper_sets_nominal_meet_bands
  regression.tactile_feedback_sets_meet_bands
  regression.fault_scenarios_degrade_as_documented ${_broken}
  PROPERTIES LABELS regression TIMEOUT 600)
# each runs a -j 2 batch: let ctest count them as two processors
set_tests_properties(regression.paper_sets_nominal_meet_bands
  regression.tactile_feedback_sets_meet_bands
  regression.fault_scenarios_degrade_as_documented ${_broken} PROPERTIES PROCESSORS 2)
