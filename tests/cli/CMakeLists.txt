# cli.: the octotrav program run as a process on inputs the tests write, and on the bundled
# data; and the picture library it uses.
octotrav_add_test(cli_image_test PREFIX cli
  SOURCES PngTest.cpp GridPictureTest.cpp CanvasTest.cpp
  LIBS octotrav::octotrav_image octotrav::octotrav_core)

if(TARGET octotrav-cli)
  find_program(OCTOTRAV_CONVERT_OCTREE convert_octree)
  octotrav_add_test(cli_command_test PREFIX cli
    SOURCES CliTestSupport.cpp BuildCommandTest.cpp QueryCommandTest.cpp InfoCommandTest.cpp
            ExportCommandTest.cpp DispatchTest.cpp CommandLineTest.cpp BuildProgressTest.cpp
    LIBS octotrav::octotrav_core octotrav::octotrav_image util)
  target_compile_definitions(cli_command_test PRIVATE
    OCTOTRAV_CLI_BINARY="$<TARGET_FILE:octotrav-cli>"
    OCTOTRAV_BUNDLED_DATA="${PROJECT_SOURCE_DIR}/data"
    OCTOTRAV_ROBOT_CONFIG="${PROJECT_SOURCE_DIR}/config/robots/tracked_rescue.yaml"
    OCTOTRAV_PROJECT_VERSION="${PROJECT_VERSION}"
    OCTOTRAV_CONVERT_OCTREE="$<$<BOOL:${OCTOTRAV_CONVERT_OCTREE}>:${OCTOTRAV_CONVERT_OCTREE}>")
  if(NOT TARGET octotrav_tactile_tools)
    target_compile_definitions(cli_command_test PRIVATE OCTOTRAV_TEST_NO_TACTILE)
  endif()
  if(NOT TARGET octotrav_scenarios)
    target_compile_definitions(cli_command_test PRIVATE OCTOTRAV_TEST_NO_SCENARIOS)
  endif()
  add_dependencies(cli_command_test octotrav-cli)

  # info --json read by a JSON parser and compared with the key: value lines.
  add_test(NAME cli.info_json_parses
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_info_json.py
            $<TARGET_FILE:octotrav-cli> ${PROJECT_SOURCE_DIR}/data/fast-gicp-hdl32)
  # The man pages the build made from the programs' help: every option in them.
  set(_man_programs $<TARGET_FILE:octotrav-cli>)
  if(TARGET octotrav-server)
    list(APPEND _man_programs $<TARGET_FILE:octotrav-server>)
  endif()
  add_test(NAME cli.man_pages_name_every_option
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_man_pages.py
            ${CMAKE_BINARY_DIR}/share/man/man1 ${_man_programs})
  set_tests_properties(cli.info_json_parses cli.man_pages_name_every_option
    PROPERTIES LABELS cli TIMEOUT 300)
endif()
