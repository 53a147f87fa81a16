# dds. tests: the real octotrav-server process and clients over config/cyclonedds-loopback.xml,
# one DDS domain per test (support/TestDomains.h).
if(NOT OCTOTRAV_BUILD_DDS OR NOT TARGET octotrav-server OR NOT TARGET octotrav_client)
  return()
endif()

add_executable(octotrav_dds_vanishing_client VanishingClient.cpp)
octotrav_set_warnings(octotrav_dds_vanishing_client)
target_link_libraries(octotrav_dds_vanishing_client PRIVATE octotrav::octotrav_client)

set(_dds_env "CYCLONEDDS_URI=file://${PROJECT_SOURCE_DIR}/config/cyclonedds-loopback.xml")
octotrav_add_test(dds_server_test PREFIX dds
  SOURCES DdsServerTest.cpp support/ServerProcess.cpp
  LIBS octotrav::octotrav_client octotrav::octotrav_core
  ENV ${_dds_env}
  TIMEOUT 600)
target_include_directories(dds_server_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(dds_server_test PRIVATE
  OCTOTRAV_SERVER_PATH="$<TARGET_FILE:octotrav-server>"
  OCTOTRAV_VANISHING_CLIENT_PATH="$<TARGET_FILE:octotrav_dds_vanishing_client>"
  OCTOTRAV_EXAMPLE_PLANNER_PATH="$<TARGET_FILE:octotrav_example_planner>"
  OCTOTRAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(dds_server_test octotrav-server octotrav_dds_vanishing_client
  octotrav_example_planner)
if(TARGET octotrav::octotrav_tactile)
  target_compile_definitions(dds_server_test PRIVATE OCTOTRAV_HAVE_TACTILE)
endif()

# octotrav_dds_server_test(name SOURCES ... LIBS ...): a test that starts the real server
# (support/ServerProcess) and talks to it over the loopback configuration.
function(octotrav_dds_server_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  octotrav_add_test(${name} PREFIX dds
    SOURCES ${ARG_SOURCES} support/ServerProcess.cpp
    LIBS octotrav::octotrav_client octotrav::octotrav_core ${ARG_LIBS}
    ENV ${_dds_env}
    TIMEOUT 600)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    OCTOTRAV_SERVER_PATH="$<TARGET_FILE:octotrav-server>"
    OCTOTRAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(${name} octotrav-server)
endfunction()

# --refresh-every and --refresh-idle-ms on the real server.
octotrav_dds_server_test(dds_refresh_test SOURCES DdsRefreshTest.cpp LIBS octotrav::octotrav_robot)

# The domain order and the log levels on the real server.
octotrav_dds_server_test(dds_command_line_test SOURCES DdsCommandLineTest.cpp)

# The server's map scheme, without DDS.
octotrav_add_test(dds_left_right_map_test PREFIX dds
  SOURCES LeftRightMapTest.cpp
  LIBS octotrav::octotrav_map_service)

# The service's traversability refresh (every N scans, idle, before saves), without DDS.
octotrav_add_test(dds_map_service_refresh_test PREFIX dds
  SOURCES MapServiceRefreshTest.cpp
  LIBS octotrav::octotrav_map_service)

# Changes from several threads reach the listener (MapUpdate) in revision order, without DDS.
octotrav_add_test(dds_map_service_change_order_test PREFIX dds
  SOURCES MapServiceChangeOrderTest.cpp
  LIBS octotrav::octotrav_map_service)

# A change's entries are the answers a query gives, flags included, without DDS.
octotrav_add_test(dds_map_service_change_entries_test PREFIX dds
  SOURCES MapServiceChangeEntriesTest.cpp
  LIBS octotrav::octotrav_map_service)

# The service's tactile input: no contact, contacts, a build without the layer; without DDS.
octotrav_add_test(dds_map_service_tactile_test PREFIX dds
  SOURCES MapServiceTactileTest.cpp
  LIBS octotrav::octotrav_map_service octotrav::octotrav_robot)

# The second copy of the service's map taking the first's estimates, without DDS.
octotrav_add_test(dds_map_service_estimate_share_test PREFIX dds
  SOURCES MapServiceEstimateShareTest.cpp
  LIBS octotrav::octotrav_map_service)

# The service's kept predictions, in both copies of its map, against a service without.
octotrav_add_test(dds_map_service_prediction_memo_test PREFIX dds
  SOURCES MapServicePredictionMemoTest.cpp
  LIBS octotrav::octotrav_map_service)

# The server's options, the domain order and its log, without DDS.
octotrav_add_test(dds_server_options_test PREFIX dds
  SOURCES ServerOptionsTest.cpp DomainOrderTest.cpp ServerLogTest.cpp
  LIBS octotrav::octotrav_server_cli)

# The ROS 2 interface files of idl/octotrav_msgs/ are what the IDL says.
add_test(NAME dds.idl_matches_ros2_interfaces
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/idl/tools/idl_to_ros2.py --check)
set_tests_properties(dds.idl_matches_ros2_interfaces PROPERTIES LABELS dds TIMEOUT 60)

# The threads of a scan when the service chooses them (--threads auto), without DDS.
octotrav_add_test(dds_scan_thread_policy_test PREFIX dds
  SOURCES ScanThreadPolicyTest.cpp
  LIBS octotrav::octotrav_map_service)
