# tacsim batch --plots: the summary and the report's figures in one go (what scripts/run does),
# drawn in the batch's own process, with the folder printed, the run's own figures and the
# report pages (the batch's and the run's; tests/report opens them in a browser). -DTACSIM
# -DDATA -DOUT
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${TACSIM} batch ${DATA}/tiny_a.yaml --trials 1 -j 1 --out ${OUT} --plots
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "tacsim batch --plots exited ${rc}: ${out}${err}")
endif()
string(FIND "${out}" "figures: ${OUT}/plots" at)
if(at EQUAL -1)
  message(FATAL_ERROR "tacsim batch --plots does not print where the figures are:\n${out}${err}")
endif()
foreach(png fig6_track_errors fig7_wall_paths fig8_body_error feedback_paths)
  if(NOT EXISTS ${OUT}/plots/${png}.png)
    message(FATAL_ERROR "tacsim batch --plots drew no ${png}.png (report.log: see ${OUT})")
  endif()
endforeach()
foreach(file report.html tiny_a-seed11/report.html tiny_a-seed11/plots/run_timeline.svg
        tiny_a-seed11/plots/run_paths.svg)
  if(NOT EXISTS ${OUT}/${file})
    message(FATAL_ERROR "tacsim batch --plots wrote no ${file}:\n${out}${err}")
  endif()
endforeach()
string(FIND "${err}" "figures and pages drawn" at)
if(at EQUAL -1)
  message(FATAL_ERROR "tacsim batch --plots printed no progress of the drawing:\n${err}")
endif()
file(READ ${OUT}/summary.md md)
string(FIND "${md}" "## Batch" at)
if(at EQUAL -1)
  message(FATAL_ERROR "summary.md lost its batch section with --plots")
endif()
