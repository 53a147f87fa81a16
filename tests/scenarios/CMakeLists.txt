# Unit tests of the scenario library (ctest names scenario.<Suite>.<Case>) and one ctest per
# shipped scene, scenario.<scene>, each a short Release run checked against its expectations.
octotrav_add_test(scenario_unit_tests PREFIX scenario
  SOURCES SolidTest.cpp SolidBvhTest.cpp Vlp16Test.cpp RobotPathTest.cpp SceneLoaderTest.cpp
          GroundTruthTest.cpp ScenarioScoresTest.cpp ScenarioCommandTest.cpp
          TactileSimulatorTest.cpp
  LIBS octotrav::octotrav_scenarios octotrav::octotrav_tactile octotrav::octotrav_robot)

add_executable(scenario_scene_test SceneRunTest.cpp)
octotrav_set_warnings(scenario_scene_test)
target_include_directories(scenario_scene_test PRIVATE ${OCTOTRAV_TEST_SUPPORT_DIR})
target_link_libraries(scenario_scene_test PRIVATE GTest::gtest octotrav::octotrav_scenarios
                      octotrav::octotrav_robot)

# A miss listed in known_misses.txt (what the map does not meet yet; docs/scenarios.md, "Known
# misses") is printed with its figures and reports the scene's run as skipped; any other miss
# fails it.
file(GLOB OCTOTRAV_SCENES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/*.yaml)
foreach(scene_file ${OCTOTRAV_SCENES})
  get_filename_component(scene ${scene_file} NAME_WE)
  add_test(NAME scenario.${scene} COMMAND scenario_scene_test ${scene_file}
           --known-misses ${CMAKE_CURRENT_SOURCE_DIR}/known_misses.txt)
  set_tests_properties(scenario.${scene} PROPERTIES LABELS "scenario;scene" TIMEOUT 900
                       SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
endforeach()
