# the `tacsim` command line
file(GLOB TACSIM_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_executable(tacsim ${TACSIM_APP_SOURCES})
target_link_libraries(tacsim PRIVATE tacsim_sim tacsim_scenario CLI11::CLI11)
tacsim_target_warnings(tacsim)
