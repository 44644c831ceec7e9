add_executable(mapcomm-simulate main.cpp)
target_link_libraries(mapcomm-simulate PRIVATE mapcomm_app mapcomm_view)
