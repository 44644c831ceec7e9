# The predecessor's QP decoder (the paper's equation 3) as a baseline, solved with Ipopt
# (pkg-config module "ipopt", e.g. Debian's coinor-libipopt-dev). The core never depends on it.
# Without Ipopt the target is skipped; tests/qp and tools/decoder_timing check for it.
find_package(PkgConfig)
if(PkgConfig_FOUND)
  pkg_check_modules(IPOPT IMPORTED_TARGET GLOBAL ipopt)
endif()
if(NOT TARGET PkgConfig::IPOPT)
  message(STATUS "mapcomm_qp: Ipopt not found (pkg-config ipopt); the QP baseline decoder is not built")
  return()
endif()

add_library(mapcomm_qp src/QpDecoder.cpp)
target_include_directories(mapcomm_qp PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mapcomm_qp PUBLIC mapcomm_core PRIVATE PkgConfig::IPOPT)
