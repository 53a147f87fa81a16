# Benchmarks and measurement programs. Google Benchmark kernels are run once on tiny input by
# the test command (ctest label "benchmarks") so that they cannot rot.
if(OCTOTRAV_BUILD_TOOLS)
  add_executable(octotrav_ring_coverage ring_coverage.cpp)
  octotrav_set_warnings(octotrav_ring_coverage)
  target_link_libraries(octotrav_ring_coverage PRIVATE octotrav::octotrav_core octotrav_dep::pcl)
endif()
