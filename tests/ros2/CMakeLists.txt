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
target_include_directories(ros2_cdr_golden_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

# The pure parts, no DDS.
octotrav_add_test(ros2_io_test PREFIX ros2
  SOURCES PointCloudDecoderTest.cpp TransformBufferTest.cpp PendingCloudsTest.cpp
          GridAndMarkersTest.cpp
  LIBS octotrav::octotrav_ros2_io)
