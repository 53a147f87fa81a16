cmake_minimum_required(VERSION 3.22)
project(octotrav VERSION 0.1.0 LANGUAGES C CXX)

option(OCTOTRAV_BUILD_TESTS "Build the GoogleTest suites" ON)
option(OCTOTRAV_BUILD_TOOLS "Build the octotrav command line (needs PCL)" ON)
option(OCTOTRAV_BUILD_DDS "Build the DDS server and clients (needs Cyclone DDS)" ON)
option(OCTOTRAV_BUILD_PYTHON "Build the Python package (needs pybind11)" ON)
option(OCTOTRAV_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(OCTOTRAV_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
set(OCTOTRAV_PARTS "all" CACHE STRING "Folders to build (all, or a list such as octree_trav), for quick iterations on one part")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Everything lands in build/bin and build/lib so that programs find the robot config
# relative to themselves (../share or the source tree recorded at configure time).
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_BUILD_RPATH ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../lib")

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
include(OctoTravDeps)
include(OctoTravTargets)

if(OCTOTRAV_BUILD_TESTS)
  enable_testing()
endif()

# Dependency order: core -> robot loader -> tactile -> scenarios -> command line -> idl -> server
# -> clients -> tools.
set(_octotrav_dds_parts idl server clients/cpp clients/python)
foreach(part octree_trav tactile_layer scenarios command_line idl server clients/cpp clients/python
             tools)
  if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt OR
     NOT (OCTOTRAV_PARTS STREQUAL "all" OR part IN_LIST OCTOTRAV_PARTS))
    continue()
  endif()
  if((part IN_LIST _octotrav_dds_parts AND NOT OCTOTRAV_BUILD_DDS) OR
     (part STREQUAL "clients/python" AND NOT OCTOTRAV_BUILD_PYTHON) OR
     (part STREQUAL "tools" AND NOT OCTOTRAV_BUILD_TOOLS) OR
     (part STREQUAL "command_line" AND NOT (OCTOTRAV_BUILD_TOOLS OR OCTOTRAV_BUILD_DDS)))
    continue()
  endif()
  add_subdirectory(${part})
endforeach()

# Benchmarks before the tests: tests/benchmarks runs each benchmark program once.
if(OCTOTRAV_BUILD_BENCHMARKS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/CMakeLists.txt)
  add_subdirectory(benchmarks)
endif()
if(OCTOTRAV_BUILD_TESTS)
  add_subdirectory(tests)
endif()

install(DIRECTORY config/ DESTINATION ${CMAKE_INSTALL_DATADIR}/octotrav/config)
