# DDS wire types: mapcomm.idl -> C++ by fastddsgen, at build time, into the build tree.
# The generated sources are never committed; they are rebuilt whenever mapcomm.idl changes.
find_program(FASTDDSGEN_EXECUTABLE NAMES fastddsgen
  DOC "eProsima Fast DDS IDL code generator (Debian package: fastddsgen)")
if(NOT FASTDDSGEN_EXECUTABLE)
  message(FATAL_ERROR
    "fastddsgen not found: it is needed to generate the DDS types from idl/mapcomm.idl. "
    "Install it (Debian: apt-get install fastddsgen) or pass -DFASTDDSGEN_EXECUTABLE=/path/to/fastddsgen.")
endif()

set(MAPCOMM_IDL_FILE ${CMAKE_CURRENT_SOURCE_DIR}/mapcomm.idl)
set(MAPCOMM_IDL_GENERATED_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(MAPCOMM_IDL_GENERATED
  ${MAPCOMM_IDL_GENERATED_DIR}/mapcomm.h
  ${MAPCOMM_IDL_GENERATED_DIR}/mapcomm.cxx
  ${MAPCOMM_IDL_GENERATED_DIR}/mapcommPubSubTypes.h
  ${MAPCOMM_IDL_GENERATED_DIR}/mapcommPubSubTypes.cxx
)

# fastddsgen needs its output directory to exist. It runs in the source dir so that the IDL is
# found by its bare name (the generated #include lines and guards then do not carry a path).
add_custom_command(
  OUTPUT ${MAPCOMM_IDL_GENERATED}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${MAPCOMM_IDL_GENERATED_DIR}
  COMMAND ${FASTDDSGEN_EXECUTABLE} -replace -d ${MAPCOMM_IDL_GENERATED_DIR} mapcomm.idl
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
  DEPENDS ${MAPCOMM_IDL_FILE}
  COMMENT "fastddsgen: generating the DDS types from idl/mapcomm.idl"
  VERBATIM
)

add_library(mapcomm_idl STATIC ${MAPCOMM_IDL_GENERATED})
target_include_directories(mapcomm_idl PUBLIC ${MAPCOMM_IDL_GENERATED_DIR})
target_link_libraries(mapcomm_idl PUBLIC fastcdr fastrtps)
# Generated code: not ours to fix; keep the project's -Wall -Wextra output readable.
target_compile_options(mapcomm_idl PRIVATE -w)
set_target_properties(mapcomm_idl PROPERTIES POSITION_INDEPENDENT_CODE ON)
