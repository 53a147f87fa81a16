# Tests of the tactile layer (ctest names tactile.<Suite>.<Case>).
if(NOT TARGET octotrav_tactile_tools)
  return()
endif()

octotrav_add_test(tactile_tests PREFIX tactile
  SOURCES
    MonotoneCurveTest.cpp
    PadCalibrationTest.cpp
    FrameValidatorTest.cpp
    PoseBufferTest.cpp
    ContactKinematicsTest.cpp
    TactileFuserTest.cpp
    PressureInterpolatorTest.cpp
    PressureRendererTest.cpp
    TactileCommandTest.cpp
  LIBS octotrav::octotrav_tactile_tools octotrav::octotrav_tactile octotrav::octotrav_robot
       octotrav_dep::cairo
  ENV "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
target_compile_definitions(tactile_tests PRIVATE
  OCTOTRAV_TACTILE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
target_include_directories(tactile_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
