add_executable(mapcomm-actor main.cpp JournalReplay.cpp SensorLink.cpp)
target_link_libraries(mapcomm-actor PRIVATE mapcomm_app mapcomm_live_view mapcomm_transport)
