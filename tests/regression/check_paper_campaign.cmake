# The paper campaign (scenarios/paper, 32 runs) with its slip schedule: `tacsim calibrate
# --functional` must find the campaign's trackball scale (trackball scale_factor 1/1.04, so
# k_scale 1.04 +- K_TOLERANCE), and the mean coverage of sets 2-5 must stay within
# COVERAGE_POINTS of the paper's Table II (set 1 is off by one lost-contact flight, seed 105, that
# has nothing to do with slip: docs/batch.md). The campaign must also reproduce the "Measured
# Table II" that docs/batch.md states (N, yaw error mean/min/max/std, coverage per set and in
# total; DOC_TABLE) and README its coverage sentence (README), so a documented number cannot drift
# from the code.
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${TACSIM} batch ${SCENARIOS} -j 2 --quiet --out ${OUT}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "tacsim batch exited ${rc} (a run failed?):\n${out}${err}")
endif()
execute_process(COMMAND ${TACSIM} calibrate ${OUT} --functional --median-window 3 --json
                RESULT_VARIABLE rc OUTPUT_VARIABLE fit ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "tacsim calibrate --functional exited ${rc}:\n${fit}${err}")
endif()
string(JSON k GET "${fit}" k_scale)
if(k LESS 1.02 OR k GREATER 1.06)
  message(FATAL_ERROR "k_scale fitted on functional windows is ${k}, want 1.04 +- 0.02")
endif()
# paper Table II coverage +- 5 points (if() compares as floating-point numbers)
set(band_set2 95.0 105.0)
set(band_set3 55.1 65.1)
set(band_set4 78.1 88.1)
set(band_set5 88.3 98.3)
file(READ ${OUT}/summary.json summary)
string(JSON count LENGTH "${summary}" scenarios)
math(EXPR last "${count} - 1")
set(checked 0)
foreach(i RANGE ${last})
  string(JSON set GET "${summary}" scenarios ${i} paper_set)
  if(NOT DEFINED band_${set})
    continue()
  endif()
  list(GET band_${set} 0 lo)
  list(GET band_${set} 1 hi)
  string(JSON coverage GET "${summary}" scenarios ${i} coverage_pct_mean)
  if(coverage LESS lo OR coverage GREATER hi)
    message(FATAL_ERROR "${set} mean coverage ${coverage} %, want ${lo}..${hi} % (paper +- 5)")
  endif()
  math(EXPR checked "${checked} + 1")
  message(STATUS "${set}: coverage ${coverage} % in ${lo}..${hi} %")
endforeach()
if(NOT checked EQUAL 4)
  message(FATAL_ERROR "found ${checked} of the paper sets 2-5 in the batch")
endif()
message(STATUS "k_scale (functional windows) ${k}")

# the documented "Measured Table II" (docs/batch.md) against this batch's summary.json
execute_process(COMMAND python3 ${CMAKE_CURRENT_LIST_DIR}/check_documented_table.py ${DOC_TABLE}
                        ${OUT}/summary.json ${README}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${out}${err}")
endif()
message(STATUS "${out}")
