# ros2. tests: OctoTrav as a ROS 2 system sees it, without ROS 2 installed. The pure parts
# (PointCloud2 decoding, the transform buffer, grid and marker building) without DDS; the wire
# with golden CDR bytes; the real octotrav-server with standard messages over loopback.
if(NOT OCTOTRAV_BUILD_DDS OR NOT TARGET octotrav::idl)
  return()
endif()

set(_ros2_env "CYCLONEDDS_URI=file://${PROJECT_SOURCE_DIR}/config/cyclonedds-loopback.xml")

octotrav_add_test(ros2_cdr_golden_test PREFIX ros2
  SOURCES CdrGoldenTest.cpp support/RawDds.cpp
  LIBS octotrav::idl
  ENV ${_ros2_env})
target_include_directories(ros2_cdr_golden_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
  ${PROJECT_SOURCE_DIR}/tests/dds)

# The pure parts, no DDS.
octotrav_add_test(ros2_io_test PREFIX ros2
  SOURCES PointCloudDecoderTest.cpp TransformBufferTest.cpp PendingCloudsTest.cpp
          GridAndMarkersTest.cpp
  LIBS octotrav::octotrav_ros2_io)

# The real server and a ROS 2 robot's messages over loopback, one DDS domain per test
# (tests/dds/support/TestDomains.h, the one table of test domains). The server process support
# is the dds. tests'.
if(TARGET octotrav-server AND TARGET octotrav_client)
  octotrav_add_test(ros2_server_test PREFIX ros2
    SOURCES Ros2ServerTest.cpp support/RawDds.cpp
            ${PROJECT_SOURCE_DIR}/tests/dds/support/ServerProcess.cpp
    LIBS octotrav::octotrav_client octotrav::idl
    ENV ${_ros2_env}
    TIMEOUT 600)
  target_include_directories(ros2_server_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
    ${PROJECT_SOURCE_DIR}/tests/dds)
  target_compile_definitions(ros2_server_test PRIVATE
    OCTOTRAV_SERVER_PATH="$<TARGET_FILE:octotrav-server>"
    OCTOTRAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(ros2_server_test octotrav-server)
  if(TARGET octotrav::octotrav_tactile)
    target_compile_definitions(ros2_server_test PRIVATE OCTOTRAV_HAVE_TACTILE)
  endif()

  octotrav_add_test(ros2_options_test PREFIX ros2
    SOURCES Ros2OptionsTest.cpp
    LIBS octotrav::octotrav_server_cli)
  target_compile_definitions(ros2_options_test PRIVATE
    OCTOTRAV_SERVER_PATH="$<TARGET_FILE:octotrav-server>")
  add_dependencies(ros2_options_test octotrav-server)
endif()

# The ROS 2 package idl/octotrav_msgs/ against the IDL, each parsed on its own; and a check that
# the checker catches altered copies (swapped, retyped, dropped fields, a missing dependency).
add_test(NAME ros2.interfaces_match_idl
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_ros2_interfaces.py
          ${PROJECT_SOURCE_DIR}/idl)
add_test(NAME ros2.interfaces_check_catches_drift
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_ros2_interfaces.py --self-test
          ${PROJECT_SOURCE_DIR}/idl)
set_tests_properties(ros2.interfaces_match_idl ros2.interfaces_check_catches_drift
  PROPERTIES LABELS ros2 TIMEOUT 60)
