# the `tacsim` command line
file(GLOB TACSIM_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_executable(tacsim ${TACSIM_APP_SOURCES})
target_link_libraries(tacsim PRIVATE tacsim_sim tacsim_scenario tacsim_metrics CLI11::CLI11)
tacsim_target_warnings(tacsim)
# render, view and run --video; without it those commands say "built without rendering", exit 3
if(TACSIM_BUILD_RENDER)
  target_link_libraries(tacsim PRIVATE tacsim_render)
  target_compile_definitions(tacsim PRIVATE TACSIM_HAVE_RENDER=1)
else()
  target_compile_definitions(tacsim PRIVATE TACSIM_HAVE_RENDER=0)
endif()
