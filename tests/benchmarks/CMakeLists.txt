# Each benchmark program once on tiny input (ctest label "benchmarks"), so that none can rot:
# three scans of the flat floor recorded, ingested by every engine, the kernels on a 3 m site,
# the scenario comparison on one scene.
#
# Every test runs through expect.sh: it passes only when the program exits with the status
# expected (0, or 2 for a refusal of bad input) AND its output shows what is expected. ctest's
# PASS_REGULAR_EXPRESSION alone ignores the exit status, so a program whose own checks fail
# after printing the expected line would pass.
#   octotrav_bench_test(NAME [EXIT N] [SKIP N] [MATCH ERE...] [REJECT ERE...] COMMAND ARGS...)
# adds the test with the label "benchmarks"; other properties are set after it.
set(_expect ${CMAKE_CURRENT_SOURCE_DIR}/expect.sh)
function(octotrav_bench_test name)
  cmake_parse_arguments(T "" "EXIT;SKIP" "MATCH;REJECT;COMMAND" ${ARGN})
  set(args)
  if(DEFINED T_EXIT)
    list(APPEND args --exit ${T_EXIT})
  endif()
  if(DEFINED T_SKIP)
    list(APPEND args --skip ${T_SKIP})
  endif()
  foreach(re IN LISTS T_MATCH)
    list(APPEND args --match "${re}")
  endforeach()
  foreach(re IN LISTS T_REJECT)
    list(APPEND args --reject "${re}")
  endforeach()
  add_test(NAME ${name} COMMAND ${_expect} ${args} -- ${T_COMMAND})
  set_tests_properties(${name} PROPERTIES LABELS benchmarks)
endfunction()

if(TARGET octotrav_bench_make_scans AND TARGET octotrav_bench_ingest)
  set(_make $<TARGET_FILE:octotrav_bench_make_scans>)
  set(_ingest $<TARGET_FILE:octotrav_bench_ingest>)
  set(_scans ${CMAKE_CURRENT_BINARY_DIR}/flat_floor_3.scans)
  octotrav_bench_test(benchmarks.make_scans MATCH "^3 scans"
                      COMMAND ${_make} flat_floor --max-scans 3 --out ${_scans})
  set_tests_properties(benchmarks.make_scans PROPERTIES FIXTURES_SETUP bench_scans)
  foreach(engine exact octomap)
    octotrav_bench_test(benchmarks.ingest_${engine} MATCH "\"scans\":3,"
                        COMMAND ${_ingest} --engine ${engine} --resolution 0.1 --scans ${_scans}
                                --full-recompute --io ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(benchmarks.ingest_${engine} PROPERTIES FIXTURES_REQUIRED bench_scans)
  endforeach()
  # Ours estimating every dependent voxel anew (the baseline of the folding): nothing folded.
  octotrav_bench_test(benchmarks.ingest_ours_no_fold MATCH "\"folded_per_scan\":0,"
                      COMMAND ${_ingest} --engine ours --resolution 0.1 --scans ${_scans} --no-fold)
  set_tests_properties(benchmarks.ingest_ours_no_fold PROPERTIES FIXTURES_REQUIRED bench_scans)
  # Ours also saves its map, for the kernels' queries of a saved map below.
  set(_bench_map ${CMAKE_CURRENT_BINARY_DIR}/flat_floor_3.ot)
  octotrav_bench_test(benchmarks.ingest_ours MATCH "\"scans\":3,"
                      COMMAND ${_ingest} --engine ours --resolution 0.1 --scans ${_scans}
                              --full-recompute --io ${CMAKE_CURRENT_BINARY_DIR}
                              --save ${_bench_map})
  set_tests_properties(benchmarks.ingest_ours PROPERTIES FIXTURES_REQUIRED bench_scans
                       FIXTURES_SETUP bench_map)
  # Resumed from that map: the last of the three scans again, on the loaded map.
  octotrav_bench_test(benchmarks.ingest_resumed MATCH "\"scans\":1,\"points\""
                      COMMAND ${_ingest} --engine ours --scans ${_scans} --map ${_bench_map}
                              --first-scan 2)
  set_tests_properties(benchmarks.ingest_resumed PROPERTIES
                       FIXTURES_REQUIRED "bench_scans;bench_map")
  octotrav_bench_test(benchmarks.ingest_simulated MATCH "\"scans\":2,"
                      COMMAND ${_ingest} --engine ours --scene flat_floor --max-scans 2)
  octotrav_bench_test(benchmarks.ingest_refuses_bad_input EXIT 2 MATCH "is not a scan file"
                      COMMAND ${_ingest} --engine ours
                              --scans ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt)
  # A file cut inside its first scan's points: the count it claims is refused, not allocated.
  octotrav_bench_test(benchmarks.ingest_refuses_truncated_file EXIT 2
                      MATCH "ends after 0 of its 3 scans"
                      COMMAND sh -c "head -c 1000 '${_scans}' > '${CMAKE_CURRENT_BINARY_DIR}/cut.scans' && exec '${_ingest}' --engine ours --scans '${CMAKE_CURRENT_BINARY_DIR}/cut.scans'")
  set_tests_properties(benchmarks.ingest_refuses_truncated_file PROPERTIES
                       FIXTURES_REQUIRED bench_scans)
endif()
if(TARGET octotrav_bench_kernels)
  set(_kernels $<TARGET_FILE:octotrav_bench_kernels>)
  # A kernel that fails (a map that cannot be saved, read or loaded) prints "ERROR OCCURRED" and
  # makes the program exit 1.
  octotrav_bench_test(benchmarks.kernels MATCH "BM_MapLoad" REJECT "ERROR OCCURRED"
                      COMMAND ${_kernels} --site-m 3 --benchmark_min_time=0.001)
  if(TARGET octotrav_bench_ingest AND TARGET octotrav_bench_make_scans)
    octotrav_bench_test(benchmarks.kernels_map MATCH "BM_MapQueries10kBatch.*inferred="
                        REJECT "cannot load" "ERROR OCCURRED"
                        COMMAND ${_kernels} --site-m 3 --map ${_bench_map} --x0 -3 --y0 -3
                                --size 6 --benchmark_filter=BM_MapQueries
                                --benchmark_min_time=0.001)
    set_tests_properties(benchmarks.kernels_map PROPERTIES FIXTURES_REQUIRED bench_map)
    octotrav_bench_test(benchmarks.kernels_refuses_bad_size EXIT 2
                        MATCH "--size needs a number above 0"
                        COMMAND ${_kernels} --map ${_bench_map} --size -1)
  endif()
endif()
if(TARGET octotrav_bench_scenarios)
  octotrav_bench_test(benchmarks.scenarios MATCH "\"scenes\":1,"
                      COMMAND $<TARGET_FILE:octotrav_bench_scenarios> step_05)
endif()
if(TARGET octotrav_bench_dds AND TARGET octotrav-server AND TARGET octotrav_bench_ingest)
  # dds_smoke.sh exits 1 when one of its checks fails (a streaming figure missing or not a
  # number, a line that is not JSON, a streaming p99 without scans, the server's exit).
  octotrav_bench_test(benchmarks.dds MATCH "\"clients4_qps\":"
                      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dds_smoke.sh
                              $<TARGET_FILE_DIR:octotrav_bench_dds> ${PROJECT_SOURCE_DIR}/config
                              ${_scans} ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(benchmarks.dds PROPERTIES LABELS "benchmarks;dds"
                       FIXTURES_REQUIRED bench_scans TIMEOUT 120)
endif()
if(TARGET octotrav-cli)
  # The labelled LiDAR benchmark (benchmarks/kitti_labels.py) on three simulated labelled scans
  # at 0.1 m: it reads the SemanticKITTI layout, builds and asks the map, prints its tables and
  # writes the failing places and the picture. Its figures are not checked here: real data is
  # scored with the data's folder as an argument (benchmarks/README.md). Skipped when Debian's
  # python3 lacks numpy, scipy, matplotlib or yaml.
  octotrav_bench_test(benchmarks.kitti_labels SKIP 77
                      MATCH "^\\| pooled +\\| footprint unsafe +\\| [0-9.]+% " "^By range"
                            "^By class" "^\\| all labelled ground +\\| 10-30 "
                      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/kitti_labels_smoke.sh
                              $<TARGET_FILE:octotrav-cli> ${PROJECT_SOURCE_DIR}
                              ${CMAKE_CURRENT_BINARY_DIR}/kitti_labels)
  set_tests_properties(benchmarks.kitti_labels PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
  # A folder without sequences is refused (exit 2, the folder named).
  octotrav_bench_test(benchmarks.kitti_labels_refuses_empty_folder EXIT 2
                      MATCH "no sequence folder"
                      COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/benchmarks/kitti_labels.py
                              --octotrav $<TARGET_FILE:octotrav-cli> ${CMAKE_CURRENT_SOURCE_DIR})
endif()
