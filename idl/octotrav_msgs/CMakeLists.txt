# The ROS 2 package octotrav_msgs (built by colcon in a ROS 2 workspace, not by OctoTrav's own
# build). The files are derived from idl/*.idl by idl/tools/idl_to_ros2.py; a test keeps them so.
cmake_minimum_required(VERSION 3.16)
project(octotrav_msgs)
find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(std_msgs REQUIRED)
find_package(geometry_msgs REQUIRED)
file(GLOB _msgs RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} msg/*.msg)
file(GLOB _srvs RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} srv/*.srv)
rosidl_generate_interfaces(${PROJECT_NAME} ${_msgs} ${_srvs}
  DEPENDENCIES builtin_interfaces std_msgs geometry_msgs)
ament_package()
