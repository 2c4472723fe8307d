# `tacsim bag info`: on the MCAP talker bag, exit 0 and its storage, file, message count and each
# topic's type, format and count as its metadata.yaml states them; on a truncated copy and on a
# bag whose metadata.yaml names an unknown storage, exit 2 and one line that names the file;
# `tacsim bag echo` decodes the String topic and refuses a serialization format other than cdr
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})

function(expect_output args rc_want)
  execute_process(COMMAND ${TACSIM} ${args} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  if(NOT rc EQUAL rc_want)
    message(FATAL_ERROR "tacsim ${args}: exit ${rc}, expected ${rc_want}\n${out}${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
  set(err "${err}" PARENT_SCOPE)
endfunction()

function(expect_match text regex what)
  if(NOT text MATCHES "${regex}")
    message(FATAL_ERROR "${what}: no match for '${regex}' in:\n${text}")
  endif()
endfunction()

set(talker ${DATA}/mcap/talker)
expect_output("bag;info;${talker}" 0)
expect_match("${out}" "Storage id: +mcap\n" "bag info")
expect_match("${out}" "Files: +talker.mcap\n" "bag info")
expect_match("${out}" "Messages: +20\n" "bag info")
expect_match("${out}" "Duration: +4.531096768 s\n" "bag info")
expect_match("${out}" "\n +/topic +std_msgs/msg/String +cdr +10\n" "bag info")
expect_match("${out}" "\n +/rosout +rcl_interfaces/msg/Log +cdr +10\n" "bag info")
expect_match("${out}" "\n +/parameter_events +rcl_interfaces/msg/ParameterEvent +cdr +0\n"
             "bag info")
if(out MATCHES "warning")
  message(FATAL_ERROR "bag info warns on a consistent bag:\n${out}")
endif()

# the split bag without metadata.yaml: three files in name order
expect_output("bag;info;${DATA}/sqlite3/multiple_files" 0)
expect_match("${out}" "Files: +multiple_files_0.db3\n +multiple_files_1.db3\n +multiple_files_2.db3\n"
             "bag info")
expect_match("${out}" "\n +/chatter +std_msgs/msg/String +cdr +3177\n" "bag info")

# a truncated copy: exit 2, one line naming the file
file(COPY ${talker}/talker.mcap DESTINATION ${OUT} NO_SOURCE_PERMISSIONS)
execute_process(COMMAND truncate -s 6000 ${OUT}/talker.mcap RESULT_VARIABLE trc)
if(NOT trc EQUAL 0)
  message(FATAL_ERROR "truncate failed")
endif()
expect_output("bag;info;${OUT}/talker.mcap" 2)
expect_match("${err}" "^tacsim bag info: [^\n]*/cli/talker.mcap: [^\n]*truncated[^\n]*\n$"
             "bag info on a truncated file")

# an unknown storage id in metadata.yaml
file(COPY ${DATA}/sqlite3/talker DESTINATION ${OUT}/unknown NO_SOURCE_PERMISSIONS)
file(READ ${OUT}/unknown/talker/metadata.yaml meta)
string(REPLACE "storage_identifier: sqlite3" "storage_identifier: rosbag_v1" meta "${meta}")
file(WRITE ${OUT}/unknown/talker/metadata.yaml "${meta}")
expect_output("bag;info;${OUT}/unknown/talker" 2)
expect_match("${err}" "metadata.yaml: unknown storage id 'rosbag_v1'" "bag info")

# decoding: the talker's strings; wrong_format refused naming file and topic
expect_output("bag;echo;${talker};/topic;--limit;2" 0)
expect_match("${out}" "^1585866235.112609068 Hello, world! 0\n[0-9.]+ Hello, world! 1\n$" "bag echo")
expect_output("bag;info;${DATA}/mcap/wrong_rmw_test" 0)
expect_match("${out}" "/test_topic +test_msgs/msg/BasicTypes +wrong_format +3" "bag info")
expect_output("bag;echo;${DATA}/mcap/wrong_rmw_test;/test_topic" 2)
if(NOT out STREQUAL "")
  message(FATAL_ERROR "bag echo printed before refusing:\n${out}")
endif()
expect_match("${err}" "wrong_rmw_test_0.mcap: topic /test_topic: serialization format 'wrong_format', not cdr"
             "bag echo")
