# Tests of mapcomm-prepare-map: the inclination formula against a brute-force computation, the
# area averaging, and the built executable on small GeoTIFFs / PNGs written with GDAL.
add_executable(mapcomm_prepare_map_tests PrepareMapTest.cpp)
target_link_libraries(mapcomm_prepare_map_tests PRIVATE mapcomm_prepare_map_lib mapcomm_io mapcomm_core GTest::gtest_main)
target_compile_definitions(mapcomm_prepare_map_tests PRIVATE
  MAPCOMM_PREPARE_MAP_EXE="$<TARGET_FILE:mapcomm-prepare-map>")
add_dependencies(mapcomm_prepare_map_tests mapcomm-prepare-map)
gtest_discover_tests(mapcomm_prepare_map_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
