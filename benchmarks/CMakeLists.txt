# Benchmarks and measurement programs (benchmarks/README.md). `benchmarks/run` builds them in
# Release and prints the comparison table; the test command runs each once on tiny input (ctest
# label "benchmarks") so that they cannot rot.
if(OCTOTRAV_BUILD_TOOLS)
  add_executable(octotrav_ring_coverage ring_coverage.cpp)
  octotrav_set_warnings(octotrav_ring_coverage)
  target_link_libraries(octotrav_ring_coverage PRIVATE octotrav::octotrav_core octotrav_dep::pcl)
endif()

if(TARGET octotrav_scenarios)
  add_library(octotrav_bench_support STATIC src/ScanFile.cpp src/SimulatedScans.cpp)
  octotrav_set_warnings(octotrav_bench_support)
  target_include_directories(octotrav_bench_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(octotrav_bench_support PUBLIC octotrav::octotrav_core
                        octotrav::octotrav_scenarios octotrav::octotrav_robot octotrav::octotrav_util)

  add_executable(octotrav_bench_make_scans src/make_scans_main.cpp)
  octotrav_set_warnings(octotrav_bench_make_scans)
  target_link_libraries(octotrav_bench_make_scans PRIVATE octotrav_bench_support)

  add_executable(octotrav_bench_ingest src/ingest_main.cpp)
  octotrav_set_warnings(octotrav_bench_ingest)
  target_link_libraries(octotrav_bench_ingest PRIVATE octotrav_bench_support)
endif()

if(TARGET octotrav_robot)
  add_executable(octotrav_bench_kernels src/kernels_main.cpp)
  octotrav_set_warnings(octotrav_bench_kernels)
  target_link_libraries(octotrav_bench_kernels PRIVATE octotrav::octotrav_core
                        octotrav::octotrav_robot benchmark::benchmark)
endif()

if(TARGET octotrav_scenarios)
  add_executable(octotrav_bench_scenarios src/scenarios_main.cpp)
  octotrav_set_warnings(octotrav_bench_scenarios)
  target_link_libraries(octotrav_bench_scenarios PRIVATE octotrav::octotrav_scenarios
                        octotrav::octotrav_robot)
endif()

if(TARGET octotrav_client AND TARGET octotrav_bench_support)
  add_executable(octotrav_bench_dds src/dds_main.cpp)
  octotrav_set_warnings(octotrav_bench_dds)
  target_link_libraries(octotrav_bench_dds PRIVATE octotrav_bench_support octotrav::octotrav_client)
endif()
