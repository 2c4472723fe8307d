# render: off-screen video, PNG frames and the viewer (only with TACSIM_BUILD_RENDER)
if(NOT TARGET tacsim_render)
  return()
endif()
set(_render_out ${CMAKE_CURRENT_BINARY_DIR}/out)
set(_data ${CMAKE_CURRENT_SOURCE_DIR}/data)

# GL-free parts: camera framings, path geoms, text panel, frame times
tacsim_add_test(NAME render_unit_tests
  SOURCES camera_rig_test.cc overlay_test.cc
  LIBS tacsim_render
  LABELS unit)

# OSMesa recording and the viewer under Xvfb (each test skips when GL is unavailable)
tacsim_add_test(NAME render_integration_tests
  SOURCES video_recorder_test.cc viewer_test.cc
  LIBS tacsim_render tacsim_sim tacsim_scenario
  LABELS integration
  TIMEOUT 120)
target_compile_definitions(render_integration_tests PRIVATE
  RENDER_TEST_OUT="${_render_out}" TACSIM_BINARY="$<TARGET_FILE:tacsim>")

# libOSMesa.so.8 stand-ins: one cannot make a context, one makes a context MuJoCo cannot use
add_library(tacsim_fake_osmesa SHARED fake_osmesa.c)
set_target_properties(tacsim_fake_osmesa PROPERTIES OUTPUT_NAME OSMesa VERSION 8 SOVERSION 8
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/fake_osmesa)
add_library(tacsim_fake_osmesa_current SHARED fake_osmesa.c)
target_compile_definitions(tacsim_fake_osmesa_current PRIVATE TACSIM_FAKE_OSMESA_CURRENT=1)
set_target_properties(tacsim_fake_osmesa_current PROPERTIES OUTPUT_NAME OSMesa VERSION 8
  SOVERSION 8 LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/fake_osmesa_current)

# building render_integration_tests builds everything these tests run
add_dependencies(render_integration_tests tacsim render_unit_tests tacsim_fake_osmesa
  tacsim_fake_osmesa_current)

set(_tacsim $<TARGET_FILE:tacsim>)
set(_check ${CMAKE_CURRENT_SOURCE_DIR}/check_cli.cmake)
add_test(NAME render.cli_mp4
  COMMAND ${CMAKE_COMMAND} -DTACSIM=${_tacsim}
          "-DARGS=render|${_data}/render_short.yaml|--duration|0.5|--width|320|--height|240|--out|${_render_out}/cli.mp4"
          -DEXPECT_RC=0 -DSKIP_RC=3 "-DEXPECT_STDOUT=15 frames (320x240"
          -DEXPECT_FILE=${_render_out}/cli.mp4 -P ${_check})
add_test(NAME render.cli_egl_backend
  COMMAND ${CMAKE_COMMAND} -DTACSIM=${_tacsim}
          "-DARGS=render|${_data}/render_short.yaml|--duration|0.3|--width|320|--height|240|--backend|egl|--camera|top|--out|${_render_out}/egl.mp4"
          -DEXPECT_RC=0 -DSKIP_RC=3 "-DEXPECT_STDOUT=egl (device"
          -DEXPECT_FILE=${_render_out}/egl.mp4 -P ${_check})
add_test(NAME render.cli_no_gl_context_exits_3
  COMMAND ${CMAKE_COMMAND} -DTACSIM=${_tacsim}
          "-DARGS=render|${_data}/render_short.yaml|--duration|0.3|--out|${_render_out}/none.mp4"
          -DEXPECT_RC=3 "-DEXPECT_STDERR=rendering skipped: no osmesa GL context"
          -DLIBRARY_PATH=${CMAKE_CURRENT_BINARY_DIR}/fake_osmesa -P ${_check})
add_test(NAME render.cli_unusable_gl_context_exits_3
  COMMAND ${CMAKE_COMMAND} -DTACSIM=${_tacsim}
          "-DARGS=render|${_data}/render_short.yaml|--duration|0.3|--out|${_render_out}/none.mp4"
          -DEXPECT_RC=3 "-DEXPECT_STDERR=rendering skipped: MuJoCo cannot use the GL context"
          -DLIBRARY_PATH=${CMAKE_CURRENT_BINARY_DIR}/fake_osmesa_current -P ${_check})
add_test(NAME render.cli_view_without_display_exits_3
  COMMAND ${CMAKE_COMMAND} -DTACSIM=${_tacsim}
          "-DARGS=view|${_data}/render_short.yaml|--duration|0.3"
          -DEXPECT_RC=3 "-DEXPECT_STDERR=rendering skipped: no display" -DUNSET_DISPLAY=1
          -P ${_check})
add_test(NAME render.cli_frame_too_large_exits_2
  COMMAND ${CMAKE_COMMAND} -DTACSIM=${_tacsim}
          "-DARGS=render|${_data}/render_short.yaml|--width|4096|--out|${_render_out}/big.mp4"
          -DEXPECT_RC=2 "-DEXPECT_STDERR=does not fit the model's off-screen buffer" -P ${_check})
set_tests_properties(render.cli_mp4 render.cli_egl_backend render.cli_no_gl_context_exits_3
  render.cli_unusable_gl_context_exits_3 render.cli_view_without_display_exits_3 render.cli_frame_too_large_exits_2
  PROPERTIES LABELS integration TIMEOUT 60 SKIP_REGULAR_EXPRESSION "SKIPPED:")
