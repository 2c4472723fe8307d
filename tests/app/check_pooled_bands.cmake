# `tacsim check BATCH_DIR` evaluates the scenario's expect_batch: bands on summary.json's pooled
# statistics: a band that holds passes (exit 0), one that cannot hold fails (exit 1) with the
# pooled value listed; a single run folder says its pooled bands need a batch; a summary that
# pools other runs than the folder holds, or none at all, is no pass.
file(REMOVE_RECURSE ${OUT})
set(bands "expect_batch={runs_scored: {min: 2, max: 2}, coverage_pct: {min: 0, max: 100}, on_track_pct@0.1.p50: {band: 50}}")
execute_process(COMMAND ${TACSIM} batch ${SCENARIO} --trials 2 -j 2 --quiet --out ${OUT}/batch
                        "--set=${bands}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "tacsim batch exited ${rc}: ${out}${err}")
endif()

execute_process(COMMAND ${TACSIM} check -v ${OUT}/batch RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "pooled bands that hold: tacsim check exited ${rc}: ${out}${err}")
endif()
if(NOT out MATCHES "summary.json \\[short_line, 2 trials pooled\\]: 5 pooled bands, 0 failed")
  message(FATAL_ERROR "no pooled block of 5 bands over 2 trials: ${out}")
endif()
# the pooled coverage is the mean of the two runs' coverage (summary.json coverage_pct_mean)
file(READ ${OUT}/batch/summary.json summary)
string(JSON mean GET "${summary}" scenarios 0 coverage_pct_mean)
string(JSON runs LENGTH "${summary}" runs)
if(NOT runs EQUAL 2)
  message(FATAL_ERROR "summary.json lists ${runs} runs, want 2")
endif()
if(NOT out MATCHES "ok   pooled coverage_pct = ([0-9.e+-]+), want >= 0")
  message(FATAL_ERROR "the pooled coverage band is not listed: ${out}")
endif()
set(printed ${CMAKE_MATCH_1})
execute_process(COMMAND python3 -c "import sys; sys.exit(abs(float('${printed}') - ${mean}) > 1e-4 * max(1.0, abs(${mean})))"
                RESULT_VARIABLE differs)
if(NOT differs EQUAL 0)
  message(FATAL_ERROR "pooled coverage printed ${printed}, summary.json says ${mean}")
endif()

# a band that cannot hold, in the resolved scenario.yaml of every run folder
file(GLOB run_dirs ${OUT}/batch/short_line-seed*)
foreach(dir ${run_dirs})
  file(READ ${dir}/scenario.yaml yaml)
  string(REPLACE "band: 50.0" "band: 0.0001" yaml "${yaml}")
  file(WRITE ${dir}/scenario.yaml "${yaml}")
endforeach()
execute_process(COMMAND ${TACSIM} check ${OUT}/batch RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(NOT rc EQUAL 1)
  message(FATAL_ERROR "a pooled on-track median within 0.0001 % of zero (measured -0.06 %): "
                      "tacsim check exited ${rc}: ${out}${err}")
endif()
if(NOT out MATCHES "FAIL pooled on_track_pct@0.1.p50 = -?[0-9.e-]+, want \\|x\\| <= 0.0001")
  message(FATAL_ERROR "the failed pooled band and its value are not listed: ${out}")
endif()
if(NOT out MATCHES "5 pooled bands, 1 failed")
  message(FATAL_ERROR "want exactly one of the 5 pooled checks failed: ${out}")
endif()

# one run folder: no pool; it says so and checks only what every run has (its mission outcome)
list(GET run_dirs 0 one)
execute_process(COMMAND ${TACSIM} check ${one} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(NOT out MATCHES "its 3 expect_batch: bands not checked: they need a batch folder")
  message(FATAL_ERROR "a single run folder does not say that its pooled bands need a batch: "
                      "${out}${err}")
endif()
if(NOT rc EQUAL 0 OR NOT out MATCHES ": 1 bands, 0 failed" OR out MATCHES "trials pooled")
  message(FATAL_ERROR "a single run: want exit 0 with its outcome band only, got ${rc}: ${out}")
endif()

# a stale summary (a run folder gone since it was written) fails, naming both counts
file(REMOVE_RECURSE ${one})
execute_process(COMMAND ${TACSIM} check ${OUT}/batch RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(NOT rc EQUAL 1 OR NOT out MATCHES "summary.json pools 2 runs, the batch folder holds 1")
  message(FATAL_ERROR "a stale summary.json: exit ${rc}, want 1 naming the counts: ${out}${err}")
endif()
# no summary at all: bad input (exit 2) naming the file
file(REMOVE ${OUT}/batch/summary.json)
execute_process(COMMAND ${TACSIM} check ${OUT}/batch RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "summary.json: cannot open: expect_batch: bands")
  message(FATAL_ERROR "a batch without summary.json: exit ${rc}, want 2 naming it: ${out}${err}")
endif()
