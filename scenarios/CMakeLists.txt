# The scenario suite: scene files (*.yaml here), the simulated VLP-16, ground truth from the
# scenes' exact geometry, scores, and the `octotrav scenario` entry point.
octotrav_library(octotrav_scenarios SHARED SOURCES
  src/ConvexSolid.cpp
  src/CylinderSolid.cpp
  src/SolidBvh.cpp
  src/Vlp16Config.cpp
  src/Vlp16.cpp
  src/RobotPath.cpp
  src/RobotPoser.cpp
  src/Expectations.cpp
  src/KnownMisses.cpp
  src/SceneLoader.cpp
  src/SceneYamlWriter.cpp
  src/WorldGenerator.cpp
  src/SceneFiles.cpp
  src/SurfaceKind.cpp
  src/GroundTruth.cpp
  src/TruthObserver.cpp
  src/ScenarioScores.cpp
  src/ScenarioRunner.cpp
  src/ScenarioReport.cpp
  src/ScenarioCommand.cpp
  src/TactileSimulator.cpp
  src/TactileScores.cpp
)
target_include_directories(octotrav_scenarios PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(octotrav_scenarios
  PUBLIC octotrav::octotrav_core octotrav::octotrav_tactile Eigen3::Eigen
  PRIVATE octotrav::octotrav_robot octotrav::octotrav_image octotrav_dep::yaml)
# Scene files are found relative to the program, this folder being the build tree's fallback.
target_compile_definitions(octotrav_scenarios PRIVATE
  OCTOTRAV_SOURCE_SCENARIO_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
install(TARGETS octotrav_scenarios LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
file(GLOB OCTOTRAV_SCENE_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.yaml)
install(FILES ${OCTOTRAV_SCENE_FILES} DESTINATION ${CMAKE_INSTALL_DATADIR}/octotrav/scenarios)
