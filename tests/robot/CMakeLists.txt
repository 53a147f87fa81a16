# robot.*: the robot YAML loader, the URDF kinematics, the shipped config/.
set(OCTOTRAV_ROBOT_TEST_DEFS OCTOTRAV_TEST_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")

octotrav_add_test(robot_model_test PREFIX robot
  SOURCES RobotModelTest.cpp
  LIBS octotrav::octotrav_robot)
target_compile_definitions(robot_model_test PRIVATE ${OCTOTRAV_ROBOT_TEST_DEFS})

octotrav_add_test(robot_config_test PREFIX robot
  SOURCES RobotConfigTest.cpp RobotConfigBadInputTest.cpp
  LIBS octotrav::octotrav_robot)
target_compile_definitions(robot_config_test PRIVATE ${OCTOTRAV_ROBOT_TEST_DEFS})

octotrav_add_test(robot_config_path_test PREFIX robot
  SOURCES DefaultConfigPathTest.cpp
  LIBS octotrav::octotrav_robot)
target_compile_definitions(robot_config_path_test PRIVATE ${OCTOTRAV_ROBOT_TEST_DEFS})

# config/cyclonedds-loopback.xml must be accepted by the Cyclone DDS we build against.
if(OCTOTRAV_BUILD_DDS AND TARGET CycloneDDS::ddsc)
  octotrav_add_test(robot_cyclone_config_test PREFIX robot
    SOURCES CycloneConfigTest.cpp
    LIBS CycloneDDS::ddsc)
  target_compile_definitions(robot_cyclone_config_test PRIVATE ${OCTOTRAV_ROBOT_TEST_DEFS})
endif()
