# What the command lines of octotrav and octotrav-server share: the project version, CLI11's
# parse with its errors turned into our messages and exit code 2, and the order in which the
# DDS domain id is chosen. No DDS here: the server hands the chosen id to Cyclone itself.
octotrav_library(octotrav_command_line STATIC SOURCES
  ProjectVersion.cpp HelpFormatter.cpp CommandLineParse.cpp UsageError.cpp DomainOrder.cpp)
target_include_directories(octotrav_command_line PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(octotrav_command_line PUBLIC CLI11::CLI11 octotrav::octotrav_core)
# The one place the version comes from: project(... VERSION ...) in the top CMakeLists.
set_source_files_properties(ProjectVersion.cpp PROPERTIES
  COMPILE_DEFINITIONS "OCTOTRAV_PROJECT_VERSION=\"${PROJECT_VERSION}\"")
