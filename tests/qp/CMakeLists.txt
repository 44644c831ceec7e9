# Tests of the QP baseline decoder (common/qp): dense least-norm reference, KKT checks, dependent
# template rows, and a noise-free in-process run against the Kalman decoder. A few seconds.
if(NOT TARGET mapcomm_qp)
  message(STATUS "tests/qp: mapcomm_qp is not built (no Ipopt); skipping its tests")
  return()
endif()
add_executable(mapcomm_qp_tests QpDecoderTest.cpp)
target_include_directories(mapcomm_qp_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../support)
target_link_libraries(mapcomm_qp_tests PRIVATE mapcomm_qp mapcomm_io mapcomm_core GTest::gtest_main)
get_filename_component(MAPCOMM_QP_TEST_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
target_compile_definitions(mapcomm_qp_tests PRIVATE MAPCOMM_SOURCE_DIR="${MAPCOMM_QP_TEST_ROOT}")
gtest_discover_tests(mapcomm_qp_tests TEST_PREFIX "qp." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120 LABELS qp)
