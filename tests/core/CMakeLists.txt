add_executable(octotrav_registry_reader RegistryReader.cpp)
octotrav_set_warnings(octotrav_registry_reader)
target_link_libraries(octotrav_registry_reader PRIVATE octotrav::octotrav_core)

octotrav_add_test(core_tests PREFIX core
  SOURCES TravOcTreeNodeTest.cpp TravOcTreeIoTest.cpp TraversabilityEstimatorTest.cpp
          IncrementalUpdateTest.cpp TraversabilityMapTest.cpp RegistryTest.cpp
          FastInsertionTest.cpp VoxelIndexTest.cpp ColumnInferenceTest.cpp QueryPointsTest.cpp
          TravOcTreeTouchTest.cpp NodePoolTest.cpp EstimateLogTest.cpp TreePathCursorTest.cpp DirtyCellsTest.cpp
          WorkerPoolTest.cpp PredictionMemoTest.cpp FoldChangesTest.cpp SymmetricEigen3Test.cpp
          ChangedColumnsTest.cpp ClampedFreeMaskTest.cpp SlabTest.cpp AtomicFileTest.cpp
          PathCostTest.cpp
  LIBS octotrav::octotrav_core)
target_compile_definitions(core_tests PRIVATE
  OCTOTRAV_REGISTRY_READER="$<TARGET_FILE:octotrav_registry_reader>")
add_dependencies(core_tests octotrav_registry_reader)
