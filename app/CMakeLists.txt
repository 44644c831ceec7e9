# What the programs and tools share: the command line, logging, stop signals, the progress line
# and the choice of the Actor's decoder.
add_library(mapcomm_app
  src/CommandLine.cpp
  src/DecoderChoice.cpp
  src/ExitCodes.cpp
  src/Log.cpp
  src/Progress.cpp
  src/RunOptions.cpp
  src/StopSignal.cpp
)
target_include_directories(mapcomm_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mapcomm_app PUBLIC mapcomm_core mapcomm_io)
if(TARGET mapcomm_qp)
  target_link_libraries(mapcomm_app PRIVATE mapcomm_qp)
  target_compile_definitions(mapcomm_app PRIVATE MAPCOMM_HAVE_QP=1)
endif()
