# octotrav_client: the C++ client library planners link (idl + Cyclone DDS only).
if(NOT OCTOTRAV_BUILD_DDS)
  return()
endif()

octotrav_library(octotrav_client SHARED SOURCES src/Client.cpp)
target_include_directories(octotrav_client
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(octotrav_client PRIVATE octotrav::idl)
install(TARGETS octotrav_client LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})

add_executable(octotrav_example_planner examples/example_planner.cpp)
octotrav_set_warnings(octotrav_example_planner)
target_link_libraries(octotrav_example_planner PRIVATE octotrav::octotrav_client)
