find_package(benchmark REQUIRED)
# Core speed and memory on the paper's sizes and beyond (Google Benchmark; not part of the tests).
add_executable(mapcomm-bench-core CoreBench.cpp)
target_include_directories(mapcomm-bench-core PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(mapcomm-bench-core PRIVATE MAPCOMM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(mapcomm-bench-core PRIVATE mapcomm_core mapcomm_io mapcomm_view mapcomm_app benchmark::benchmark)

# The live view's cost to the loop, in one process (bench/run-view-overhead measures the
# two-process run).
add_executable(mapcomm-bench-view ViewOverheadBench.cpp)
target_link_libraries(mapcomm-bench-view PRIVATE mapcomm_app mapcomm_live_view PkgConfig::CPP_HTTPLIB)
