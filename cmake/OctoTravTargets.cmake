# One place for compiler flags and the helpers that every folder uses.

set(OCTOTRAV_SANITIZER_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
if(OCTOTRAV_SANITIZE)
  add_compile_options(${OCTOTRAV_SANITIZER_FLAGS})
  add_link_options(-fsanitize=address,undefined)
endif()

function(octotrav_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Werror)
  if(OCTOTRAV_SANITIZE)
    # GCC 12 reports false maybe-uninitialized warnings inside libstdc++ (<regex>, std::function)
    # when ASan instrumentation changes inlining; the Release build keeps the warning.
    target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized)
  endif()
endfunction()

# octotrav_library(name [SHARED|STATIC] SOURCES ... )
function(octotrav_library name)
  cmake_parse_arguments(ARG "SHARED;STATIC" "" "SOURCES" ${ARGN})
  if(ARG_STATIC)
    add_library(${name} STATIC ${ARG_SOURCES})
  else()
    add_library(${name} SHARED ${ARG_SOURCES})
    # Calls inside the library bind to its own functions (no PLT, and they may be inlined):
    # nothing is meant to interpose them, and the estimator's inner loops call across files.
    target_compile_options(${name} PRIVATE -fno-semantic-interposition)
  endif()
  add_library(octotrav::${name} ALIAS ${name})
  octotrav_set_warnings(${name})
endfunction()

# Helpers every test may use (TempDir.h, KnownMissReport.h).
set(OCTOTRAV_TEST_SUPPORT_DIR ${CMAKE_CURRENT_LIST_DIR}/../tests/support)

# octotrav_add_test(name PREFIX core SOURCES ... LIBS ... [LABELS ...])
# ctest names are PREFIX.Suite.Case so that a part's tests run alone (ctest -R '^core\.').
function(octotrav_add_test name)
  cmake_parse_arguments(ARG "" "PREFIX;TIMEOUT" "SOURCES;LIBS;LABELS;ENV" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  octotrav_set_warnings(${name})
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main ${ARG_LIBS})
  target_include_directories(${name} PRIVATE ${OCTOTRAV_TEST_SUPPORT_DIR})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  gtest_discover_tests(${name}
    TEST_PREFIX "${ARG_PREFIX}."
    DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS "${ARG_PREFIX};${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT} ENVIRONMENT "${ARG_ENV}")
endfunction()

# octotrav_man_page(target SUMMARY "..." [HELP_OPTION --help-all]): the man page
# share/man/man1/<program>.1 of the build tree, made by help2man from the built program's help
# and --version (so it lists every option the program has), and installed.
function(octotrav_man_page target)
  cmake_parse_arguments(ARG "" "SUMMARY;HELP_OPTION" "" ${ARGN})
  if(NOT ARG_HELP_OPTION)
    set(ARG_HELP_OPTION --help)
  endif()
  get_target_property(_program ${target} OUTPUT_NAME)
  if(NOT _program)
    set(_program ${target})
  endif()
  set(_dir ${CMAKE_BINARY_DIR}/share/man/man1)
  add_custom_command(OUTPUT ${_dir}/${_program}.1
    COMMAND ${CMAKE_COMMAND} -E make_directory ${_dir}
    COMMAND ${OCTOTRAV_HELP2MAN} --no-info --name=${ARG_SUMMARY} --help-option=${ARG_HELP_OPTION}
            --version-option=--version --output=${_dir}/${_program}.1 $<TARGET_FILE:${target}>
    DEPENDS ${target}
    COMMENT "help2man ${_program}"
    VERBATIM)
  add_custom_target(${target}_man_page ALL DEPENDS ${_dir}/${_program}.1)
  install(FILES ${_dir}/${_program}.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
endfunction()
