# Each benchmark program once on tiny input (ctest label "benchmarks"), so that none can rot:
# three scans of the flat floor recorded, ingested by every engine, the kernels on a 3 m site,
# the scenario comparison on one scene.
if(TARGET octotrav_bench_make_scans AND TARGET octotrav_bench_ingest)
  set(_scans ${CMAKE_CURRENT_BINARY_DIR}/flat_floor_3.scans)
  add_test(NAME benchmarks.make_scans
           COMMAND octotrav_bench_make_scans flat_floor --max-scans 3 --out ${_scans})
  set_tests_properties(benchmarks.make_scans PROPERTIES LABELS benchmarks
                       FIXTURES_SETUP bench_scans PASS_REGULAR_EXPRESSION "^3 scans")
  foreach(engine exact octomap)
    add_test(NAME benchmarks.ingest_${engine}
             COMMAND octotrav_bench_ingest --engine ${engine} --resolution 0.1 --scans ${_scans}
                     --full-recompute --io ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(benchmarks.ingest_${engine} PROPERTIES LABELS benchmarks
                         FIXTURES_REQUIRED bench_scans
                         PASS_REGULAR_EXPRESSION "\"scans\":3,")
  endforeach()
  # Ours estimating every dependent voxel anew (the baseline of the folding): nothing folded.
  add_test(NAME benchmarks.ingest_ours_no_fold
           COMMAND octotrav_bench_ingest --engine ours --resolution 0.1 --scans ${_scans} --no-fold)
  set_tests_properties(benchmarks.ingest_ours_no_fold PROPERTIES LABELS benchmarks
                       FIXTURES_REQUIRED bench_scans
                       PASS_REGULAR_EXPRESSION "\"folded_per_scan\":0,")
  # Ours also saves its map, for the kernels' queries of a saved map below.
  set(_bench_map ${CMAKE_CURRENT_BINARY_DIR}/flat_floor_3.ot)
  add_test(NAME benchmarks.ingest_ours
           COMMAND octotrav_bench_ingest --engine ours --resolution 0.1 --scans ${_scans}
                   --full-recompute --io ${CMAKE_CURRENT_BINARY_DIR} --save ${_bench_map})
  set_tests_properties(benchmarks.ingest_ours PROPERTIES LABELS benchmarks
                       FIXTURES_REQUIRED bench_scans FIXTURES_SETUP bench_map
                       PASS_REGULAR_EXPRESSION "\"scans\":3,")
  # Resumed from that map: the last of the three scans again, on the loaded map.
  add_test(NAME benchmarks.ingest_resumed
           COMMAND octotrav_bench_ingest --engine ours --scans ${_scans} --map ${_bench_map}
                   --first-scan 2)
  set_tests_properties(benchmarks.ingest_resumed PROPERTIES LABELS benchmarks
                       FIXTURES_REQUIRED "bench_scans;bench_map"
                       PASS_REGULAR_EXPRESSION "\"scans\":1,\"points\"")
  add_test(NAME benchmarks.ingest_simulated
           COMMAND octotrav_bench_ingest --engine ours --scene flat_floor --max-scans 2)
  set_tests_properties(benchmarks.ingest_simulated PROPERTIES LABELS benchmarks
                       PASS_REGULAR_EXPRESSION "\"scans\":2,")
  add_test(NAME benchmarks.ingest_refuses_bad_input
           COMMAND octotrav_bench_ingest --engine ours --scans ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt)
  set_tests_properties(benchmarks.ingest_refuses_bad_input PROPERTIES LABELS benchmarks
                       PASS_REGULAR_EXPRESSION "is not a scan file")
  # A file cut inside its first scan's points: the count it claims is refused, not allocated.
  add_test(NAME benchmarks.ingest_refuses_truncated_file
           COMMAND sh -c "head -c 1000 '${_scans}' > '${CMAKE_CURRENT_BINARY_DIR}/cut.scans' && exec '$<TARGET_FILE:octotrav_bench_ingest>' --engine ours --scans '${CMAKE_CURRENT_BINARY_DIR}/cut.scans'")
  set_tests_properties(benchmarks.ingest_refuses_truncated_file PROPERTIES LABELS benchmarks
                       FIXTURES_REQUIRED bench_scans
                       PASS_REGULAR_EXPRESSION "ends after 0 of its 3 scans")
endif()
if(TARGET octotrav_bench_kernels)
  add_test(NAME benchmarks.kernels
           COMMAND octotrav_bench_kernels --site-m 3 --benchmark_min_time=0.001)
  set_tests_properties(benchmarks.kernels PROPERTIES LABELS benchmarks
                       PASS_REGULAR_EXPRESSION "BM_MapLoad")
  if(TARGET octotrav_bench_ingest AND TARGET octotrav_bench_make_scans)
    add_test(NAME benchmarks.kernels_map
             COMMAND octotrav_bench_kernels --site-m 3 --map ${_bench_map} --x0 -3 --y0 -3
                     --size 6 --benchmark_filter=BM_MapQueries --benchmark_min_time=0.001)
    set_tests_properties(benchmarks.kernels_map PROPERTIES LABELS benchmarks
                         FIXTURES_REQUIRED bench_map
                         PASS_REGULAR_EXPRESSION "BM_MapQueries10kBatch.*inferred="
                         FAIL_REGULAR_EXPRESSION "cannot load")
    add_test(NAME benchmarks.kernels_refuses_bad_size
             COMMAND octotrav_bench_kernels --map ${_bench_map} --size -1)
    set_tests_properties(benchmarks.kernels_refuses_bad_size PROPERTIES LABELS benchmarks
                         PASS_REGULAR_EXPRESSION "--size needs a number above 0")
  endif()
endif()
if(TARGET octotrav_bench_scenarios)
  add_test(NAME benchmarks.scenarios COMMAND octotrav_bench_scenarios step_05)
  set_tests_properties(benchmarks.scenarios PROPERTIES LABELS benchmarks
                       PASS_REGULAR_EXPRESSION "\"scenes\":1,")
endif()
if(TARGET octotrav_bench_dds AND TARGET octotrav-server AND TARGET octotrav_bench_ingest)
  add_test(NAME benchmarks.dds
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dds_smoke.sh $<TARGET_FILE_DIR:octotrav_bench_dds>
                   ${PROJECT_SOURCE_DIR}/config ${_scans} ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(benchmarks.dds PROPERTIES LABELS "benchmarks;dds"
                       FIXTURES_REQUIRED bench_scans TIMEOUT 120
                       PASS_REGULAR_EXPRESSION "\"clients4_qps\":")
endif()
