# The only place that looks for third-party packages. Each one is wrapped in an
# octotrav_dep:: INTERFACE target so that no other file sees package variables.

find_package(octomap 1.9 REQUIRED)
add_library(octotrav_dep_octomap INTERFACE)
target_include_directories(octotrav_dep_octomap SYSTEM INTERFACE ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(octotrav_dep_octomap INTERFACE ${OCTOMAP_LIBRARIES})
add_library(octotrav_dep::octomap ALIAS octotrav_dep_octomap)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

find_package(yaml-cpp REQUIRED)
add_library(octotrav_dep_yaml INTERFACE)
if(TARGET yaml-cpp::yaml-cpp)
  target_link_libraries(octotrav_dep_yaml INTERFACE yaml-cpp::yaml-cpp)
elseif(TARGET yaml-cpp)
  target_link_libraries(octotrav_dep_yaml INTERFACE yaml-cpp)
else()
  target_include_directories(octotrav_dep_yaml SYSTEM INTERFACE ${YAML_CPP_INCLUDE_DIR})
  target_link_libraries(octotrav_dep_yaml INTERFACE ${YAML_CPP_LIBRARIES})
endif()
add_library(octotrav_dep::yaml ALIAS octotrav_dep_yaml)

find_package(urdfdom REQUIRED)
add_library(octotrav_dep_urdf INTERFACE)
target_include_directories(octotrav_dep_urdf SYSTEM INTERFACE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(octotrav_dep_urdf INTERFACE ${urdfdom_LIBRARIES})
add_library(octotrav_dep::urdf ALIAS octotrav_dep_urdf)

find_package(PkgConfig REQUIRED)
pkg_check_modules(OCTOTRAV_PNG REQUIRED IMPORTED_TARGET libpng)
pkg_check_modules(OCTOTRAV_CAIRO REQUIRED IMPORTED_TARGET cairo)
add_library(octotrav_dep_png INTERFACE)
target_link_libraries(octotrav_dep_png INTERFACE PkgConfig::OCTOTRAV_PNG)
add_library(octotrav_dep::png ALIAS octotrav_dep_png)
add_library(octotrav_dep_cairo INTERFACE)
target_link_libraries(octotrav_dep_cairo INTERFACE PkgConfig::OCTOTRAV_CAIRO)
add_library(octotrav_dep::cairo ALIAS octotrav_dep_cairo)

if(OCTOTRAV_BUILD_TOOLS)
  # Only the I/O files of tools/ (and scenario writers) include PCL headers.
  find_package(PCL 1.12 REQUIRED COMPONENTS common io filters)
  add_library(octotrav_dep_pcl INTERFACE)
  target_include_directories(octotrav_dep_pcl SYSTEM INTERFACE ${PCL_INCLUDE_DIRS})
  target_compile_definitions(octotrav_dep_pcl INTERFACE ${PCL_DEFINITIONS})
  target_link_libraries(octotrav_dep_pcl INTERFACE ${PCL_LIBRARIES})
  add_library(octotrav_dep::pcl ALIAS octotrav_dep_pcl)
endif()

if(OCTOTRAV_BUILD_DDS)
  find_package(CycloneDDS 0.10 REQUIRED)
endif()

if(OCTOTRAV_BUILD_TOOLS OR OCTOTRAV_BUILD_DDS)
  # The command lines of octotrav and octotrav-server (Debian's libcli11-dev, header only), and
  # their man pages, made from their --help at build time.
  find_package(CLI11 2.1 REQUIRED)
  find_program(OCTOTRAV_HELP2MAN help2man REQUIRED)
endif()

if(OCTOTRAV_BUILD_PYTHON)
  # Debian's interpreter is the one with python3-numpy and python3-pytest; another python3 may
  # come first on PATH.
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development NumPy)
  find_package(pybind11 CONFIG REQUIRED)
endif()

if(OCTOTRAV_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

if(OCTOTRAV_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
