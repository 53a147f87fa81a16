# octotrav_robot: fills octotrav::RobotParams from the robot's YAML and checks the URDF it
# names; URDF kinematics (fixed joints + flipper joints) for the tactile layer. Kept out of
# the core so that the core does not depend on yaml-cpp or urdfdom.
octotrav_library(octotrav_robot SHARED SOURCES
  src/YamlSection.cpp
  src/RobotModel.cpp
  src/RobotDescription.cpp
  src/RobotConfig.cpp
  src/ConfigSearch.cpp
)
target_include_directories(octotrav_robot PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(octotrav_robot
  PUBLIC octotrav::octotrav_core Eigen3::Eigen
  PRIVATE octotrav_dep::yaml octotrav_dep::urdf)
# The source tree's config/ is the last place defaultRobotConfigPath() looks (build trees);
# installed programs find <prefix>/share/octotrav/config first.
target_compile_definitions(octotrav_robot PRIVATE
  OCTOTRAV_SOURCE_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
install(TARGETS octotrav_robot LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
