find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests of the core and the file adapters (no DDS).
file(GLOB MAPCOMM_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*Test.cpp)
add_executable(mapcomm_core_tests ${MAPCOMM_CORE_TESTS})
target_include_directories(mapcomm_core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(mapcomm_core_tests PRIVATE mapcomm_core mapcomm_io GTest::gtest_main)
target_compile_definitions(mapcomm_core_tests PRIVATE MAPCOMM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(mapcomm_core_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# fuzz: the corpus replay of every fuzz harness (with MAPCOMM_FUZZ the top level adds it instead).
set(MAPCOMM_TEST_SUITES transport app view prepare_map integration qp payload docker interop python)
if(NOT MAPCOMM_FUZZ)
  list(APPEND MAPCOMM_TEST_SUITES fuzz)
endif()
foreach(suite ${MAPCOMM_TEST_SUITES})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${suite}/CMakeLists.txt)
    add_subdirectory(${suite})
  endif()
endforeach()
