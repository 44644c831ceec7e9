add_executable(mapcomm-actor main.cpp)
target_link_libraries(mapcomm-actor PRIVATE mapcomm_runtime mapcomm_live_view)
