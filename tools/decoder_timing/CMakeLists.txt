# mapcomm-decoder-timing: decoder time per step vs the Sensor horizon, Kalman vs the QP baseline
# (the paper's Section V-C). Needs the optional QP decoder (Ipopt).
if(NOT TARGET mapcomm_qp)
  message(STATUS "mapcomm-decoder-timing: mapcomm_qp is not built (no Ipopt); skipped")
  return()
endif()
add_executable(mapcomm-decoder-timing main.cpp StepTimingDecoder.cpp TimedRun.cpp TimingCsv.cpp)
target_link_libraries(mapcomm-decoder-timing PRIVATE mapcomm_qp mapcomm_io mapcomm_core mapcomm_app)
