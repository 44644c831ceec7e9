# What a person looks at (OpenCV): the run picture shared by final_map.png, the live view and
# the replay; report.html; all of a run's files. Depends on the core and io, never the reverse.
add_library(mapcomm_view
  src/RunFiles.cpp
  src/RunPicture.cpp
  src/RunReport.cpp
)
target_include_directories(mapcomm_view PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mapcomm_view PUBLIC mapcomm_io mapcomm_core PRIVATE ${OpenCV_LIBS} nlohmann_json::nlohmann_json)

# The live view of mapcomm-actor --view (cpp-httplib, Debian's libcpp-httplib-dev): apart from
# mapcomm_view so that only the programs that serve it link an HTTP library.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CPP_HTTPLIB REQUIRED IMPORTED_TARGET GLOBAL cpp-httplib)  # GLOBAL: the tests and benches use it too
add_library(mapcomm_live_view src/LiveView.cpp)
target_link_libraries(mapcomm_live_view PUBLIC mapcomm_view PRIVATE mapcomm_app PkgConfig::CPP_HTTPLIB nlohmann_json::nlohmann_json)
