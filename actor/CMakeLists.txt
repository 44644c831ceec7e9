add_executable(mapcomm-actor main.cpp)
target_link_libraries(mapcomm-actor PRIVATE mapcomm_app mapcomm_live_view mapcomm_transport)
