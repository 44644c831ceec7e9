# Tests of the DDS adapter: wire conversion and sizes, configuration, the Hello check, and DDS
# exchanges between sessions in one process over loopback UDP (no traffic leaves the host).
file(GLOB MAPCOMM_TRANSPORT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*Test.cpp)
add_executable(mapcomm_transport_tests ${MAPCOMM_TRANSPORT_TESTS})
target_include_directories(mapcomm_transport_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../support)
target_link_libraries(mapcomm_transport_tests PRIVATE mapcomm_transport_testing fastrtps GTest::gtest_main)
get_filename_component(MAPCOMM_TRANSPORT_TEST_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
target_compile_definitions(mapcomm_transport_tests PRIVATE MAPCOMM_SOURCE_DIR="${MAPCOMM_TRANSPORT_TEST_ROOT}")
# Each test runs in its own process (own DDS domain, see DdsSessionTest.cpp); the DDS tests wait
# at most a few seconds each, the timeout only catches a hang.
# Test names get the prefix "transport." so that `ctest -R transport` selects exactly this suite.
gtest_discover_tests(mapcomm_transport_tests TEST_PREFIX "transport." DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 60 LABELS transport)
