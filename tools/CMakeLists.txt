# The offline command line `octotrav`. PCL is compiled into the two I/O files only (a small
# static library), so the rest of the program never sees its headers.
add_library(octotrav_cli_pcl_io STATIC PointCloudReader.cpp PlyWriter.cpp VoxelColour.cpp)
octotrav_set_warnings(octotrav_cli_pcl_io)
target_link_libraries(octotrav_cli_pcl_io
  PUBLIC octotrav::octotrav_core octotrav::octotrav_image octotrav::octotrav_command_line
  PRIVATE octotrav_dep::pcl)

add_executable(octotrav-cli
  main.cpp
  CliSupport.cpp
  RobotParamsSource.cpp
  SensorPose.cpp
  ScanSequence.cpp
  ScanGraphReader.cpp
  BaselineOctomap.cpp
  QueryFormat.cpp
  ColorOcTreeExport.cpp
  BuildProgress.cpp
  BuildCommand.cpp
  InfoCommand.cpp
  QueryCommand.cpp
  ExportCommand.cpp
  OtherPartCommands.cpp
)
set_target_properties(octotrav-cli PROPERTIES OUTPUT_NAME octotrav)
octotrav_set_warnings(octotrav-cli)
target_link_libraries(octotrav-cli PRIVATE octotrav_cli_pcl_io octotrav::octotrav_core
  octotrav::octotrav_image octotrav::octotrav_command_line)

if(TARGET octotrav_robot)
  target_link_libraries(octotrav-cli PRIVATE octotrav::octotrav_robot)
  target_compile_definitions(octotrav-cli PRIVATE OCTOTRAV_HAVE_ROBOT_CONFIG)
endif()
if(TARGET octotrav_tactile_tools)
  target_link_libraries(octotrav-cli PRIVATE octotrav::octotrav_tactile_tools)
  target_compile_definitions(octotrav-cli PRIVATE OCTOTRAV_HAVE_TACTILE_TOOLS)
endif()
if(TARGET octotrav_scenarios)
  target_link_libraries(octotrav-cli PRIVATE octotrav::octotrav_scenarios)
  target_compile_definitions(octotrav-cli PRIVATE OCTOTRAV_HAVE_SCENARIOS)
endif()

install(TARGETS octotrav-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# --help-all: every command's options in the one page.
octotrav_man_page(octotrav-cli SUMMARY "build, query and export OctoTrav traversability maps"
  HELP_OPTION --help-all)
