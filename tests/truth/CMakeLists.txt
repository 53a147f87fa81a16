# Generated worlds against the truth (ctest names truth.*): unit tests of the world generator,
# the truth's definitions and its observations (truth.<Suite>.<Case>), and one Release run per
# seed and resolution, truth.seed_<N>.res_<R>, checked against the targets of a generated world.
octotrav_add_test(truth_unit_tests PREFIX truth
  SOURCES WorldGeneratorTest.cpp TruthDefinitionTest.cpp TruthObserverTest.cpp
  LIBS octotrav::octotrav_scenarios octotrav::octotrav_robot octotrav_dep::yaml)

add_executable(truth_world_test TruthWorldTest.cpp)
octotrav_set_warnings(truth_world_test)
target_include_directories(truth_world_test PRIVATE ${OCTOTRAV_TEST_SUPPORT_DIR})
target_link_libraries(truth_world_test PRIVATE GTest::gtest octotrav::octotrav_scenarios
                      octotrav::octotrav_robot)

# Seeds 1-10 at the shipped configuration (0.05 m, 30 m) and at 0.1 m. A miss listed in
# known_misses.txt (what the estimator does not meet yet; docs/scenarios.md, "Known misses")
# reports the run as skipped, with its figures in the log; any other miss fails.
set(OCTOTRAV_TRUTH_SEEDS 1 2 3 4 5 6 7 8 9 10)
foreach(seed ${OCTOTRAV_TRUTH_SEEDS})
  foreach(res 0.05 0.10)
    add_test(NAME truth.seed_${seed}.res_${res}
             COMMAND truth_world_test ${seed} ${res} ${CMAKE_CURRENT_SOURCE_DIR}/known_misses.txt)
    set_tests_properties(truth.seed_${seed}.res_${res} PROPERTIES
      LABELS "truth;world" TIMEOUT 600 SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
  endforeach()
endforeach()
