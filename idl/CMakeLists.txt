# The wire types: compiled by Cyclone DDS's idlc once, into the one library octotrav::idl that
# the server, the clients and the tests link. Generated files land in the build tree only.
if(NOT OCTOTRAV_BUILD_DDS)
  return()
endif()

# Debian ships idlc in cyclonedds-tools, without an imported target: find it either way.
if(TARGET CycloneDDS::idlc)
  set(OCTOTRAV_IDLC $<TARGET_FILE:CycloneDDS::idlc>)
else()
  find_program(OCTOTRAV_IDLC idlc REQUIRED)
endif()

set(OCTOTRAV_IDL_FILES Ros2Std OctoTravMsgs OctoTravSrvs)
set(_gen_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${_gen_dir})

set(_idl_sources "")
set(_idl_outputs "")
foreach(_name ${OCTOTRAV_IDL_FILES})
  list(APPEND _idl_sources ${CMAKE_CURRENT_SOURCE_DIR}/${_name}.idl)
endforeach()
foreach(_name ${OCTOTRAV_IDL_FILES})
  set(_out ${_gen_dir}/${_name}.c ${_gen_dir}/${_name}.h)
  add_custom_command(
    OUTPUT ${_out}
    COMMAND ${OCTOTRAV_IDLC} -l c -I ${CMAKE_CURRENT_SOURCE_DIR} -o ${_gen_dir}
            ${CMAKE_CURRENT_SOURCE_DIR}/${_name}.idl
    DEPENDS ${_idl_sources} ${OCTOTRAV_IDLC}
    COMMENT "idlc ${_name}.idl"
    VERBATIM)
  list(APPEND _idl_outputs ${_out})
endforeach()

# Static and position independent: compiled once, linked into the server, the client library
# and the Python module alike. The generated C is not ours, so it gets no -Werror.
add_library(octotrav_idl STATIC ${_idl_outputs})
add_library(octotrav::idl ALIAS octotrav_idl)
set_target_properties(octotrav_idl PROPERTIES POSITION_INDEPENDENT_CODE ON LINKER_LANGUAGE C)
target_include_directories(octotrav_idl SYSTEM PUBLIC $<BUILD_INTERFACE:${_gen_dir}>)
target_link_libraries(octotrav_idl PUBLIC CycloneDDS::ddsc)
# Hand-written code shared by both ends of the wire: names, QoS, error handling.
target_include_directories(octotrav_idl PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
