# The targets on the X19-only slip flights of scenarios/dual_ball (12 flights), flown twice
# on the same seeds: the paper's estimator (fusion: none) and estimator.fusion=dual_ball, each
# batch calibrated on itself and scored against the simulation's contact-point truth (summary.json
# "calibrated_physical_truth"), with the report's default 3-sample median and with the flights'
# own estimator (--median-window 1). At 0.1 m the dual-ball on-track p90 must be at least 5x
# smaller than the paper's, its p50 within 1 point of it, its off-track p10/p90 no more than 0.5
# point wider; the slip flag's pooled precision and recall at least 0.9. Measured 2026-12-20
# (docs/results/dual-ball-and-tilt.md): p90 99.70 -> 3.78 % (window 3), 63.14 -> 1.03 % (window 1);
# precision 1.000, recall 0.965.
file(REMOVE_RECURSE ${OUT})
foreach(variant paper dual)
  set(extra "")
  if(variant STREQUAL "dual")
    set(extra --set estimator.fusion=dual_ball)
  endif()
  execute_process(COMMAND ${TACSIM} batch ${SCENARIOS} -j 2 --quiet --out ${OUT}/${variant}
                          ${extra}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "tacsim batch (${variant}) exited ${rc} (a run failed?):\n${out}${err}")
  endif()
  execute_process(COMMAND ${TACSIM} report ${OUT}/${variant} --no-plots --median-window 1
                          --out ${OUT}/${variant}_window1
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "tacsim report (${variant}, window 1) exited ${rc}:\n${out}${err}")
  endif()
endforeach()

# value of the total row: METRIC (on_track_pct / off_track_pct) STAT (p10 / p50 / p90)
function(total_stat summary_file metric stat result)
  file(READ ${summary_file} summary)
  string(JSON value ERROR_VARIABLE error
         GET "${summary}" total ${metric} calibrated_physical_truth 0.1 ${stat})
  if(error)
    message(FATAL_ERROR "${summary_file}: no total.${metric}.calibrated_physical_truth: ${error}")
  endif()
  set(${result} ${value} PARENT_SCOPE)
endfunction()

foreach(window default window1)
  if(window STREQUAL "default")
    set(paper_summary ${OUT}/paper/summary.json)
    set(dual_summary ${OUT}/dual/summary.json)
  else()
    set(paper_summary ${OUT}/paper_window1/summary.json)
    set(dual_summary ${OUT}/dual_window1/summary.json)
  endif()
  foreach(variant paper dual)
    foreach(metric on_track_pct off_track_pct)
      foreach(stat p10 p50 p90)
        total_stat(${${variant}_summary} ${metric} ${stat} ${variant}_${metric}_${stat})
      endforeach()
    endforeach()
  endforeach()
  set(paper_p90 ${paper_on_track_pct_p90})
  set(dual_p90 ${dual_on_track_pct_p90})
  set(paper_p50 ${paper_on_track_pct_p50})
  set(dual_p50 ${dual_on_track_pct_p50})
  # CMake has no floating-point arithmetic (if() only compares): shrink, shift and widening
  # through one python3 -c
  execute_process(
    COMMAND python3 -c "print('%.6f %.6f %.6f' % (${paper_p90} / max(${dual_p90}, 1e-9), \
abs(${dual_p50} - ${paper_p50}), max(${paper_off_track_pct_p10} - ${dual_off_track_pct_p10}, \
${dual_off_track_pct_p90} - ${paper_off_track_pct_p90})))"
    OUTPUT_VARIABLE numbers OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "python3 failed to compare the summaries")
  endif()
  separate_arguments(numbers)
  list(GET numbers 0 shrink)
  list(GET numbers 1 shift)
  list(GET numbers 2 wider)
  message(STATUS "${window}: calibrated physical-truth on-track p90 at 0.1 m paper ${paper_p90} %"
                 " -> dual_ball ${dual_p90} % (${shrink}x), p50 ${paper_p50} -> ${dual_p50}")
  if(shrink LESS 5.0)
    message(FATAL_ERROR "${window}: on-track p90 at 0.1 m shrinks only ${shrink}x with dual_ball "
                        "(paper ${paper_p90} %, dual_ball ${dual_p90} %), want >= 5x")
  endif()
  if(shift GREATER 1.0)
    message(FATAL_ERROR "${window}: on-track p50 at 0.1 m moves by ${shift} points with dual_ball "
                        "(paper ${paper_p50} %, dual_ball ${dual_p50} %), want <= 1")
  endif()
  if(wider GREATER 0.5)
    message(FATAL_ERROR "${window}: off-track p10/p90 at 0.1 m ${dual_off_track_pct_p10}/"
                        "${dual_off_track_pct_p90} % with dual_ball, ${paper_off_track_pct_p10}/"
                        "${paper_off_track_pct_p90} % with the paper's: ${wider} points wider, "
                        "want <= 0.5")
  endif()
endforeach()

file(READ ${OUT}/dual/summary.json summary)
foreach(score precision recall)
  string(JSON value GET "${summary}" total slip_detection ${score})
  message(STATUS "slip flag ${score} ${value}")
  if(value LESS 0.9)
    message(FATAL_ERROR "slip flag ${score} on the X19-only slip flights is ${value}, want >= 0.9")
  endif()
endforeach()
