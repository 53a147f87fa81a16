# Unit tests of the scenario library (ctest names scenario.<Suite>.<Case>) and one ctest per
# shipped scene, scenario.<scene>, each a short Release run checked against its expectations.
octotrav_add_test(scenario_unit_tests PREFIX scenario
  SOURCES SolidTest.cpp SolidBvhTest.cpp Vlp16Test.cpp RobotPathTest.cpp SceneLoaderTest.cpp
          GroundTruthTest.cpp ScenarioScoresTest.cpp ScenarioCommandTest.cpp
          TactileSimulatorTest.cpp
  LIBS octotrav::octotrav_scenarios octotrav::octotrav_tactile octotrav::octotrav_robot)

add_executable(scenario_scene_test SceneRunTest.cpp)
octotrav_set_warnings(scenario_scene_test)
target_link_libraries(scenario_scene_test PRIVATE GTest::gtest octotrav::octotrav_scenarios
                      octotrav::octotrav_robot)

# Scenes that miss their expectations because of a known fault of the map, not of the scene;
# docs/scenarios.md has the numbers and the diagnosis. They are registered DISABLED, so ctest
# lists them as not run instead of hiding them; remove a name here once the map meets it.
# (none at present)
set(OCTOTRAV_SCENES_KNOWN_FAILING)

file(GLOB OCTOTRAV_SCENES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/*.yaml)
foreach(scene_file ${OCTOTRAV_SCENES})
  get_filename_component(scene ${scene_file} NAME_WE)
  add_test(NAME scenario.${scene} COMMAND scenario_scene_test ${scene_file})
  set_tests_properties(scenario.${scene} PROPERTIES LABELS "scenario;scene" TIMEOUT 900)
  if(scene IN_LIST OCTOTRAV_SCENES_KNOWN_FAILING)
    set_tests_properties(scenario.${scene} PROPERTIES DISABLED TRUE)
  endif()
endforeach()
