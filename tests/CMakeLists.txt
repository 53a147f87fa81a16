# One folder per part; ctest names start with the part's prefix (core., robot., cli., ...).
foreach(part core robot tactile scenarios truth cli dds python ros2 benchmarks)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt AND
     (OCTOTRAV_PARTS STREQUAL "all" OR "tests/${part}" IN_LIST OCTOTRAV_PARTS))
    add_subdirectory(${part})
  endif()
endforeach()
