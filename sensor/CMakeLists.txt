add_executable(mapcomm-sensor main.cpp)
target_link_libraries(mapcomm-sensor PRIVATE mapcomm_runtime)
