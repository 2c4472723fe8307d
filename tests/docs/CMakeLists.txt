# The documentation: self-contained (no document outside the repository, no issue numbers), every
# relative link resolves, the README short; and every tacsim command in the README works.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME docs.self_contained_and_linked
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_docs.py ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.self_contained_and_linked PROPERTIES LABELS unit TIMEOUT 60)
# each scenario key is documented once, in the doc: of its field in the section's schema
# (src/FOLDER/NAME.yaml, from which tools/param_gen writes the Visit strings that `tacsim keys`
# and docs/scenario-keys.md print): one doc: per field, no # comment beside it; a hand-written
# Serialize body, if any, carries no `///` comment on a visited field
add_test(NAME docs.scenario_keys_documented_once
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_key_docs_once.py
          ${PROJECT_SOURCE_DIR}/src)
set_tests_properties(docs.scenario_keys_documented_once PROPERTIES LABELS unit TIMEOUT 60)
# the check finds a schema field with two doc: entries, with a comment beside its doc, with no
# doc, and both forms of a doubled doc in a hand-written header (`///<` after the field, `///`
# lines above it), and names file:line and the key
add_test(NAME docs.key_docs_once_detects_a_doubled_key
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_key_docs_once.py
          ${CMAKE_CURRENT_SOURCE_DIR}/key_docs_once_fixture/src)
set_tests_properties(docs.key_docs_once_detects_a_doubled_key PROPERTIES LABELS unit TIMEOUT 60
  PASS_REGULAR_EXPRESSION
  "src/doubled_params.yaml:10: key 'rate_hz'.*documented twice.*src/doubled_params.yaml:18: key 'gain'.*src/doubled_params.yaml:20: key 'offset'.*no doc.*src/doubled_params.h:7: key 'rate_hz'.*src/doubled_params.h:9: key 'gain'.*5 key doc problem"
  FAIL_REGULAR_EXPRESSION "key '(plain|hidden)'")
# the generator refuses a bad schema with the message `expected` (file:line and what is wrong)
# rather than writing a header from it
function(tacsim_param_gen_refuses name fixture expected)
  add_test(NAME docs.param_gen_refuses_${name}
    COMMAND tacsim_param_gen ${CMAKE_CURRENT_SOURCE_DIR}/param_gen_fixture/${fixture}
            ${CMAKE_CURRENT_BINARY_DIR}/${fixture}.h tests/docs/param_gen_fixture/${fixture})
  set_tests_properties(docs.param_gen_refuses_${name} PROPERTIES LABELS unit TIMEOUT 60
    PASS_REGULAR_EXPRESSION "${expected}")
endfunction()
# a field without a doc: its Visit doc would be empty
tacsim_param_gen_refuses(an_undocumented_field undocumented_params.yaml
  "undocumented_params.yaml:12: error: UndocumentedParams.gain has no doc")
# a view field must name a field of the struct it is cut from
tacsim_param_gen_refuses(a_view_of_an_unknown_field bad_view_params.yaml
  "bad_view_params.yaml:17: error: `from: gains`: no field of LoopParams")
# each word of an enum once (its name table is what parsing reads)
tacsim_param_gen_refuses(a_doubled_enum_value doubled_enum_value_params.yaml
  "doubled_enum_value_params.yaml:13: error: Pairing: value held declared twice")
# the tour renders a video and flies the paper campaign: in the regular build only (the sanitizer
# build has no rendering, and scripts/test runs the same commands on the regular binary)
if(NOT TACSIM_BUILD_RENDER OR TACSIM_SANITIZE)
  message(STATUS "tests/docs: docs.readme_tour_commands_work not registered (no rendering or a "
                 "sanitizer build)")
  return()
endif()
add_test(NAME docs.readme_tour_commands_work
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_readme_tour.py
          ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/tour)
set_tests_properties(docs.readme_tour_commands_work PROPERTIES LABELS integration TIMEOUT 900
                     RUN_SERIAL TRUE)
