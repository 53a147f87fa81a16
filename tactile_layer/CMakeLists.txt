# The tactile layer: frames, calibration, kinematics, fusion into the map, interpolation and
# pressure pictures. Eigen + core + robot model; no PCL, no DDS.
if(NOT TARGET octotrav_robot)
  message(WARNING "tactile_layer: target octotrav_robot not found; the tactile layer is not built")
  return()
endif()

octotrav_library(octotrav_tactile SHARED SOURCES
  src/CsvTable.cpp
  src/PadGeometry.cpp
  src/ModuleRegistry.cpp
  src/FrameValidator.cpp
  src/MonotoneCurve.cpp
  src/PadCalibration.cpp
  src/PoseBuffer.cpp
  src/FlipperBuffer.cpp
  src/ContactKinematics.cpp
  src/TactileFuser.cpp
  src/PressureInterpolator.cpp
  src/RobotPressure.cpp
  src/ProfileSection.cpp
  src/PressureRenderer.cpp
  src/TactileRecords.cpp
)
target_include_directories(octotrav_tactile PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(octotrav_tactile
  PUBLIC octotrav::octotrav_core octotrav::octotrav_robot octotrav::octotrav_util Eigen3::Eigen
  PRIVATE octotrav_dep::cairo)
install(TARGETS octotrav_tactile LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})

# Entry points for the `octotrav` command line: `octotrav tactile ...` and the fusion of the
# tactile records of a scan sequence folder.
octotrav_library(octotrav_tactile_tools SHARED SOURCES
  src/TactileCommand.cpp
  src/SequenceRecords.cpp
)
target_link_libraries(octotrav_tactile_tools PUBLIC octotrav::octotrav_tactile)
install(TARGETS octotrav_tactile_tools LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
