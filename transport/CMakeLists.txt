# DDS adapter between the core messages and Fast DDS: wire conversion, configuration, sessions.
include(GNUInstallDirs)

add_library(mapcomm_transport
  src/DdsConfig.cpp
  src/DdsSession.cpp
  src/Handshake.cpp
  src/Hello.cpp
  src/RtpsStatisticsFilter.cpp
  src/StatisticsStrippingTransport.cpp
  src/WireCodec.cpp
)
target_include_directories(mapcomm_transport PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mapcomm_transport PUBLIC mapcomm_idl mapcomm_core fastrtps)

# The default DDS profile: the source tree's copy (so build-tree programs need no installation),
# else the installed copy (see install() below).
get_filename_component(MAPCOMM_DDS_CONFIG_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../config/dds ABSOLUTE)
target_compile_definitions(mapcomm_transport PRIVATE
  MAPCOMM_DEFAULT_PROFILE="${MAPCOMM_DDS_CONFIG_DIR}/loopback.xml"
  MAPCOMM_INSTALLED_PROFILE="${CMAKE_INSTALL_FULL_DATADIR}/mapcomm/dds/loopback.xml"
)

install(FILES
  ${MAPCOMM_DDS_CONFIG_DIR}/loopback.xml
  ${MAPCOMM_DDS_CONFIG_DIR}/two-host.xml
  ${MAPCOMM_DDS_CONFIG_DIR}/shm.xml
  DESTINATION ${CMAKE_INSTALL_DATADIR}/mapcomm/dds)
