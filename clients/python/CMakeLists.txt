# The Python package octotrav: the private compiled module octotrav._core (pybind11 over the
# C++ client) and the pure-Python package, both put into <build>/python/octotrav/ so that
# PYTHONPATH=<build>/python /usr/bin/python3 -c "import octotrav" works.
if(NOT OCTOTRAV_BUILD_PYTHON OR NOT OCTOTRAV_BUILD_DDS OR NOT TARGET octotrav_client)
  return()
endif()

set(OCTOTRAV_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/octotrav)

pybind11_add_module(octotrav_python_core MODULE src/CoreModule.cpp)
octotrav_set_warnings(octotrav_python_core)
target_link_libraries(octotrav_python_core PRIVATE octotrav::octotrav_client)
set_target_properties(octotrav_python_core PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${OCTOTRAV_PYTHON_PACKAGE_DIR}
  BUILD_RPATH ${CMAKE_BINARY_DIR}/lib)

set(_py_files __init__.py client.py)
set(_py_outputs "")
foreach(_f ${_py_files})
  add_custom_command(
    OUTPUT ${OCTOTRAV_PYTHON_PACKAGE_DIR}/${_f}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/octotrav/${_f}
            ${OCTOTRAV_PYTHON_PACKAGE_DIR}/${_f}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/octotrav/${_f})
  list(APPEND _py_outputs ${OCTOTRAV_PYTHON_PACKAGE_DIR}/${_f})
endforeach()
add_custom_target(octotrav_python ALL DEPENDS ${_py_outputs} octotrav_python_core)
