# cli.: the octotrav program run as a process on inputs the tests write, and on the bundled
# data; and the picture library it uses.
octotrav_add_test(cli_image_test PREFIX cli
  SOURCES PngTest.cpp GridPictureTest.cpp CanvasTest.cpp
  LIBS octotrav::octotrav_image octotrav::octotrav_core)

if(TARGET octotrav-cli)
  find_program(OCTOTRAV_CONVERT_OCTREE convert_octree)
  octotrav_add_test(cli_command_test PREFIX cli
    SOURCES CliTestSupport.cpp BuildCommandTest.cpp QueryCommandTest.cpp InfoCommandTest.cpp
            ExportCommandTest.cpp DispatchTest.cpp
    LIBS octotrav::octotrav_core octotrav::octotrav_image)
  target_compile_definitions(cli_command_test PRIVATE
    OCTOTRAV_CLI_BINARY="$<TARGET_FILE:octotrav-cli>"
    OCTOTRAV_BUNDLED_DATA="${PROJECT_SOURCE_DIR}/data"
    OCTOTRAV_CONVERT_OCTREE="$<$<BOOL:${OCTOTRAV_CONVERT_OCTREE}>:${OCTOTRAV_CONVERT_OCTREE}>")
  if(NOT TARGET octotrav_tactile_tools)
    target_compile_definitions(cli_command_test PRIVATE OCTOTRAV_TEST_NO_TACTILE)
  endif()
  if(NOT TARGET octotrav_scenarios)
    target_compile_definitions(cli_command_test PRIVATE OCTOTRAV_TEST_NO_SCENARIOS)
  endif()
  add_dependencies(cli_command_test octotrav-cli)
endif()
