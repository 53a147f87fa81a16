# python. tests: pytest over clients/python/tests with /usr/bin/python3, against the real
# octotrav-server over config/cyclonedds-loopback.xml (one DDS domain per test).
if(NOT TARGET octotrav_python OR NOT TARGET octotrav-server)
  return()
endif()

set(OCTOTRAV_PYTEST_PYTHON /usr/bin/python3 CACHE FILEPATH "Python that runs the python. tests")
set(_tests_dir ${PROJECT_SOURCE_DIR}/clients/python/tests)
# One ctest per pytest test, so that ctest runs them in parallel and names them python.<test>.
foreach(_t test_scan_then_query_points test_every_request_kind
           test_errors_carry_the_server_message test_no_server_times_out test_updates_iterator
           test_publish_inputs_and_refusals test_large_grid_over_one_mebibyte
           test_example_script_draws_both_pictures)
  add_test(NAME python.${_t}
    COMMAND ${OCTOTRAV_PYTEST_PYTHON} -m pytest -q -p no:cacheprovider
            ${_tests_dir}/test_client.py -k ${_t})
  set_tests_properties(python.${_t} PROPERTIES
    LABELS python
    TIMEOUT 120
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;OCTOTRAV_SERVER=$<TARGET_FILE:octotrav-server>;CYCLONEDDS_URI=file://${PROJECT_SOURCE_DIR}/config/cyclonedds-loopback.xml;MPLBACKEND=Agg")
endforeach()
