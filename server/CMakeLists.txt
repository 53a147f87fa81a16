# octotrav-server: MapService (no DDS) <- the DDS adapter <- main.cpp.
# The service is a library of its own so that other programs and tests can use it without DDS.
octotrav_library(octotrav_map_service SHARED SOURCES service/MapService.cpp
  service/ScanThreadPolicy.cpp service/TactileInput.cpp)
target_include_directories(octotrav_map_service PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(octotrav_map_service PUBLIC octotrav::octotrav_core)
if(TARGET octotrav::octotrav_tactile)
  # Tactile frames are fused only where the tactile layer is built; elsewhere they are refused.
  target_link_libraries(octotrav_map_service PRIVATE octotrav::octotrav_tactile)
  target_compile_definitions(octotrav_map_service PRIVATE OCTOTRAV_HAVE_TACTILE)
endif()

# ROS 2's standard messages without DDS: PointCloud2 decoding, the transform buffer, the
# clouds waiting for it, OccupancyGrid and marker content. Pure, so that tests need no DDS.
octotrav_library(octotrav_ros2_io STATIC SOURCES
  ros2/PointCloudDecoder.cpp ros2/TransformBuffer.cpp ros2/PendingClouds.cpp
  ros2/GridMessage.cpp ros2/SurfaceMarkers.cpp)
target_link_libraries(octotrav_ros2_io PUBLIC octotrav::octotrav_map_service)

# The program's command line and log, without DDS, so that tests parse and log as it does.
octotrav_library(octotrav_server_cli STATIC SOURCES ServerOptions.cpp LogLevel.cpp Logger.cpp
  RefusalLog.cpp)
target_link_libraries(octotrav_server_cli PUBLIC octotrav::octotrav_ros2_io
  octotrav::octotrav_command_line)

if(NOT OCTOTRAV_BUILD_DDS)
  return()
endif()

# The only code that includes dds/dds.h or a generated IDL header.
octotrav_library(octotrav_dds_adapter STATIC SOURCES dds/Conversions.cpp dds/DdsServer.cpp
  dds/Ros2Bridge.cpp dds/Ros2Messages.cpp)
target_link_libraries(octotrav_dds_adapter PUBLIC octotrav::octotrav_map_service octotrav::idl
  octotrav::octotrav_ros2_io)

add_executable(octotrav-server main.cpp)
octotrav_set_warnings(octotrav-server)
target_link_libraries(octotrav-server PRIVATE octotrav::octotrav_dds_adapter octotrav::octotrav_robot
  octotrav::octotrav_server_cli)
install(TARGETS octotrav-server RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
octotrav_man_page(octotrav-server SUMMARY "the OctoTrav traversability map service over DDS")
