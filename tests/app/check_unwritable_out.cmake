# Results that cannot be written: `tacsim run` and `tacsim batch` exit 1 (README exit status)
# with a message naming the path and the reason, never crash, and leave no folder that looks
# complete. We run as root in CI, so a chmod'ed folder would not stop us: the cases use what
# stops root too (a path under a regular file, /proc, and /dev/full for a full disk).
# -DTACSIM=... -DSCENARIO=... -DOUT=...
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
file(WRITE ${OUT}/a_file "not a folder\n")
set(short --set duration_s=2)

# expect exit status 1 and every NEEDLES string in stderr
function(expect_output_error what)
  cmake_parse_arguments(E "" "" "COMMAND;NEEDLES" ${ARGN})
  execute_process(COMMAND ${E_COMMAND} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc STREQUAL "1")
    message(FATAL_ERROR "${what}: expected exit status 1, got '${rc}':\n${out}${err}")
  endif()
  foreach(needle IN LISTS E_NEEDLES)
    string(FIND "${err}" "${needle}" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "${what}: error message lacks '${needle}':\n${err}")
    endif()
  endforeach()
  message(STATUS "${what}: exit 1, ${err}")
endfunction()

# a run folder under a regular file (ENOTDIR): refused before the run starts
expect_output_error("run --out under a file"
  COMMAND ${TACSIM} run ${SCENARIO} ${short} --out ${OUT}/a_file/run
  NEEDLES "${OUT}/a_file/run" "Not a directory")
# /proc accepts no new folders, not even from root
expect_output_error("run --out in /proc"
  COMMAND ${TACSIM} run ${SCENARIO} ${short} --out /proc/tacsim-unwritable-test
  NEEDLES "/proc/tacsim-unwritable-test" "cannot create run folder")
# an existing folder nothing can be written in (root included): --force gets past the
# "not empty" refusal, the write probe stops the run
expect_output_error("run --out /proc/self --force"
  COMMAND ${TACSIM} run ${SCENARIO} ${short} --out /proc/self --force
  NEEDLES "/proc/self" "cannot write in run folder")
expect_output_error("batch --out under a file"
  COMMAND ${TACSIM} batch ${SCENARIO} --trials 1 --quiet --out ${OUT}/a_file/batch
  NEEDLES "${OUT}/a_file/batch" "Not a directory")

# a full disk while the results are written: events.csv's temporary file is /dev/full
set(full ${OUT}/full_disk)
file(MAKE_DIRECTORY ${full})
file(CREATE_LINK /dev/full ${full}/events.csv.tmp SYMBOLIC)
expect_output_error("run with a full disk"
  COMMAND ${TACSIM} run ${SCENARIO} ${short} --out ${full} --force
  NEEDLES "${full}/events.csv" "No space left on device")
foreach(absent events.csv events.csv.tmp metrics.json)
  if(EXISTS ${full}/${absent} OR IS_SYMLINK ${full}/${absent})
    message(FATAL_ERROR "full disk: ${full}/${absent} exists; a failed write must leave neither "
                        "the file nor its temporary file, and no metrics.json (complete marker)")
  endif()
endforeach()
if(NOT EXISTS /dev/full)
  message(FATAL_ERROR "full disk: /dev/full was removed")
endif()

# the same for log.csv (written by the log writer, not WriteFileAtomic)
set(full_log ${OUT}/full_disk_log)
file(MAKE_DIRECTORY ${full_log})
file(CREATE_LINK /dev/full ${full_log}/log.csv.tmp SYMBOLIC)
expect_output_error("run with a full disk (log.csv)"
  COMMAND ${TACSIM} run ${SCENARIO} ${short} --out ${full_log} --force
  NEEDLES "${full_log}/log.csv" "No space left on device")
foreach(absent log.csv log.csv.tmp metrics.json)
  if(EXISTS ${full_log}/${absent} OR IS_SYMLINK ${full_log}/${absent})
    message(FATAL_ERROR "full disk (log.csv): ${full_log}/${absent} exists")
  endif()
endforeach()
