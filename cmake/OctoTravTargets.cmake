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
