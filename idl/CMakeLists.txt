# DDS wire types: mapcomm.idl -> C++ by fastddsgen, at build time, into the build tree.
# The generated sources are never committed; they are rebuilt whenever the IDL changes.

# mapcomm_generate_idl(TARGET IDL_FILE): a static library TARGET holding the C++ types that
# fastddsgen generates from IDL_FILE (its directory is the include directory). Checks once that
# fastddsgen is the version the project is tested with (2.3.x, whose output compiles against
# Fast DDS 2.9 / Fast CDR 1.0), and says what to install when it is missing or another version.
function(mapcomm_generate_idl target idl_file)
  if(NOT FASTDDSGEN_EXECUTABLE)
    find_program(FASTDDSGEN_EXECUTABLE NAMES fastddsgen
      DOC "eProsima Fast DDS IDL code generator (Debian package: fastddsgen)")
  endif()
  if(NOT FASTDDSGEN_EXECUTABLE)
    message(FATAL_ERROR
      "fastddsgen not found: it is needed to generate the DDS types from ${idl_file}. "
      "Install it (Debian: apt-get install fastddsgen) or pass -DFASTDDSGEN_EXECUTABLE=/path/to/fastddsgen.")
  endif()
  if(NOT FASTDDSGEN_VERSION)
    execute_process(COMMAND ${FASTDDSGEN_EXECUTABLE} -version OUTPUT_VARIABLE version_text ERROR_VARIABLE version_text
                    RESULT_VARIABLE version_rc TIMEOUT 60)
    string(REGEX MATCH "version ([0-9]+\\.[0-9]+\\.[0-9]+)" version_match "${version_text}")
    if(NOT version_rc EQUAL 0 OR NOT CMAKE_MATCH_1)
      message(FATAL_ERROR "${FASTDDSGEN_EXECUTABLE} -version did not print a version (got: ${version_text})")
    endif()
    set(FASTDDSGEN_VERSION ${CMAKE_MATCH_1} CACHE INTERNAL "fastddsgen version")
  endif()
  if(NOT FASTDDSGEN_VERSION MATCHES "^2\\.3\\.")
    message(FATAL_ERROR
      "fastddsgen ${FASTDDSGEN_VERSION} found at ${FASTDDSGEN_EXECUTABLE}; mapcomm needs 2.3.x (Debian 12's "
      "fastddsgen), whose generated code matches Fast DDS 2.9 and Fast CDR 1.0")
  endif()

  get_filename_component(idl_dir ${idl_file} DIRECTORY)
  get_filename_component(idl_name ${idl_file} NAME_WE)
  set(out_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
  set(generated ${out_dir}/${idl_name}.h ${out_dir}/${idl_name}.cxx
                ${out_dir}/${idl_name}PubSubTypes.h ${out_dir}/${idl_name}PubSubTypes.cxx)
  # fastddsgen needs its output directory to exist. It runs in the IDL's directory so that the
  # IDL is found by its bare name (the generated #include lines and guards then carry no path).
  add_custom_command(
    OUTPUT ${generated}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${out_dir}
    COMMAND ${FASTDDSGEN_EXECUTABLE} -replace -d ${out_dir} ${idl_name}.idl
    WORKING_DIRECTORY ${idl_dir}
    DEPENDS ${idl_file}
    COMMENT "fastddsgen ${FASTDDSGEN_VERSION}: generating the DDS types from ${idl_name}.idl"
    VERBATIM)
  add_library(${target} STATIC ${generated})
  target_include_directories(${target} PUBLIC ${out_dir})
  target_link_libraries(${target} PUBLIC fastcdr fastrtps)
  # Generated code: not ours to fix; keep the project's -Wall -Wextra output readable.
  target_compile_options(${target} PRIVATE -w)
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

mapcomm_generate_idl(mapcomm_idl ${CMAKE_CURRENT_SOURCE_DIR}/mapcomm.idl)
