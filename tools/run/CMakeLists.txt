add_executable(mapcomm-run main.cpp Launch.cpp ResultsMerge.cpp)
target_link_libraries(mapcomm-run PRIVATE mapcomm_app mapcomm_live_view mapcomm_transport_config nlohmann_json::nlohmann_json)
