# An out-of-tree project that uses the installed tacsim package the way a companion-computer
# build would: find_package(tacsim), link tacsim::estimator, tacsim::control and tacsim::onboard,
# nothing else.
cmake_minimum_required(VERSION 3.16)
project(tacsim_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(tacsim 0.1 REQUIRED)

# the onboard targets must not drag the simulator's dependencies along
foreach(_target tacsim::core tacsim::estimator tacsim::control tacsim::onboard)
  get_target_property(_links ${_target} INTERFACE_LINK_LIBRARIES)
  if(_links MATCHES "mujoco|yaml|GL|glfw|OSMesa|nlohmann")
    message(FATAL_ERROR "${_target} links ${_links}: the onboard libraries must need Eigen only")
  endif()
endforeach()

add_executable(odometry_consumer odometry_consumer.cc)
target_link_libraries(odometry_consumer PRIVATE tacsim::estimator tacsim::control)

# a companion-computer node wrapping the flight stack (the shape a ROS 2 node would take)
add_executable(companion_node companion_node.cc)
target_link_libraries(companion_node PRIVATE tacsim::onboard)
# drives the stack with a simulated flight's recorded samples (tacsim run --flight-record)
add_executable(flight_replay flight_replay.cc)
target_link_libraries(flight_replay PRIVATE tacsim::onboard)
