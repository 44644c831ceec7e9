# What the programs and tools share: the command line, logging, stop signals, the run journal
# (restart), the test crash points, the allocator
# setting and the choice of the Actor's decoder.
add_library(mapcomm_app
  src/Allocator.cpp
  src/CommandLine.cpp
  src/CrashPoint.cpp
  src/DecoderChoice.cpp
  src/ExitCodes.cpp
  src/Log.cpp
  src/Progress.cpp
  src/RunJournal.cpp
  src/RunOptions.cpp
  src/StopSignal.cpp
)
target_include_directories(mapcomm_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mapcomm_app PUBLIC mapcomm_core mapcomm_io)
if(TARGET mapcomm_qp)
  target_link_libraries(mapcomm_app PRIVATE mapcomm_qp)
  target_compile_definitions(mapcomm_app PRIVATE MAPCOMM_HAVE_QP=1)
endif()

# The live view of mapcomm-actor --view (cpp-httplib, Debian's libcpp-httplib-dev): apart from
# mapcomm_app so that only the programs that serve it link an HTTP library.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CPP_HTTPLIB REQUIRED IMPORTED_TARGET GLOBAL cpp-httplib)  # GLOBAL: the tests and benches use it too
add_library(mapcomm_live_view src/LiveView.cpp)
target_include_directories(mapcomm_live_view PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mapcomm_live_view PUBLIC mapcomm_core mapcomm_io PRIVATE PkgConfig::CPP_HTTPLIB nlohmann_json::nlohmann_json)
