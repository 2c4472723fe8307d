# tacsim_render: off-screen rendering (OSMesa default, EGL option), the GLFW viewer, MP4 (ffmpeg
# pipe) and PNG (libpng) output. The only code that touches GL; src/sim stays GL-free.
#
# OSMesa and EGL are loaded at run time (dlopen), never linked, and libGL is never linked either
# (measured with MuJoCo 2.2.2): MuJoCo's GL loader picks the platform library loaded in the process,
# and with two of them loaded mjr_makeContext fails. Only their headers are needed here.
add_library(tacsim_render
  camera_rig.cc
  ffmpeg_pipe.cc
  gl_context.cc
  gl_egl.cc
  gl_osmesa.cc
  mjr_guard.cc
  png_io.cc
  render_options.cc
  run_overlay.cc
  scene_decorations.cc
  scene_renderer.cc
  video_recorder.cc
  viewer.cc)
target_link_libraries(tacsim_render PUBLIC tacsim_sim mujoco::mujoco)
tacsim_target_warnings(tacsim_render)
target_link_libraries(tacsim_render PRIVATE glfw PNG::PNG ${CMAKE_DL_LIBS})
target_include_directories(tacsim_render PRIVATE ${OSMESA_INCLUDE_DIRS})

find_path(TACSIM_EGL_INCLUDE_DIR EGL/egl.h)
if(TACSIM_EGL_INCLUDE_DIR)
  target_include_directories(tacsim_render PRIVATE ${TACSIM_EGL_INCLUDE_DIR})
  target_compile_definitions(tacsim_render PRIVATE TACSIM_RENDER_HAVE_EGL=1)
else()
  message(STATUS "tacsim_render: EGL headers not found; --backend egl will report unavailable")
  target_compile_definitions(tacsim_render PRIVATE TACSIM_RENDER_HAVE_EGL=0)
endif()
