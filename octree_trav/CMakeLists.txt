# Status, assertions and atomic files: shared by the core and every part beside it.
add_subdirectory(util)

# The core: a shared library, so that the TravOcTree registration is never dropped and
# AbstractOcTree::read finds the type in every program that links it.
octotrav_library(octotrav_core SHARED SOURCES
  src/HugePages.cpp
  src/NodePool.cpp
  src/WorkerPool.cpp
  src/TravOcTreeNode.cpp
  src/TravOcTree.cpp
  src/TravOcTreeBatchUpdate.cpp
  src/TravOcTreeBuffer.cpp
  src/FreeSpaceCaster.cpp
  src/insertion/ClampedFreeMask.cpp
  src/insertion/ScanPoints.cpp
  src/insertion/ScanInserter.cpp
  src/ChangedColumns.cpp
  src/ChangedVoxels.cpp
  src/FootprintStateCache.cpp
  src/RobotParams.cpp
  src/VoxelIndex.cpp
  src/PlaneFit.cpp
  src/SymmetricEigen3.cpp
  src/TraversabilityEstimator.cpp
  src/ColumnInference.cpp
  src/PredictionMemo.cpp
  src/TreeSearchBatch.cpp
  src/query/PathCost.cpp
  src/TraversabilityMap.cpp
)
target_include_directories(octotrav_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
find_package(Threads REQUIRED)
target_link_libraries(octotrav_core PUBLIC octotrav::octotrav_util octotrav_dep::octomap Eigen3::Eigen
  Threads::Threads)
# Keep the library even where the linker drops unused shared libraries.
target_link_options(octotrav_core INTERFACE "LINKER:--no-as-needed")
install(TARGETS octotrav_core LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})

# Beside the core: loading RobotParams from YAML + URDF, and writing pictures.
foreach(sub robot image)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt AND
     (OCTOTRAV_PARTS STREQUAL "all" OR "octree_trav/${sub}" IN_LIST OCTOTRAV_PARTS))
    add_subdirectory(${sub})
  endif()
endforeach()
