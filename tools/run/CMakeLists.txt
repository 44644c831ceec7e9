add_executable(mapcomm-run main.cpp ResultsMerge.cpp)
target_link_libraries(mapcomm-run PRIVATE mapcomm_app mapcomm_live_view mapcomm_security nlohmann_json::nlohmann_json)
