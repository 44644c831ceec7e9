# What the two programs and the launcher share: the command line, logging, stop signals.
add_library(mapcomm_app
  src/Allocator.cpp
  src/Log.cpp
  src/RunOptions.cpp
  src/StopSignal.cpp
)
target_include_directories(mapcomm_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mapcomm_app PUBLIC mapcomm_core mapcomm_io)
