# The live view's HTTP server (cpp-httplib), on 127.0.0.1; the progress line (a pseudo-terminal);
# the exit codes.
add_executable(mapcomm_app_tests ExitCodesTest.cpp LiveViewTest.cpp ProgressTest.cpp)
target_include_directories(mapcomm_app_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(mapcomm_app_tests PRIVATE MAPCOMM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(mapcomm_app_tests PRIVATE mapcomm_live_view mapcomm_app PkgConfig::CPP_HTTPLIB nlohmann_json::nlohmann_json GTest::gtest_main)
gtest_discover_tests(mapcomm_app_tests TEST_PREFIX "app." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120 LABELS app)
