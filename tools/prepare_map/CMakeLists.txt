# mapcomm-prepare-map: DEM (anything GDAL reads) -> normalised inclination map PNG + provenance.
find_package(GDAL REQUIRED)

# The formula and the DEM reader, shared by the executable and its tests.
add_library(mapcomm_prepare_map_lib STATIC
  Inclination.cpp
  DemReader.cpp
)
target_include_directories(mapcomm_prepare_map_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mapcomm_prepare_map_lib PUBLIC GDAL::GDAL)

add_executable(mapcomm-prepare-map main.cpp MapStats.cpp)
target_link_libraries(mapcomm-prepare-map PRIVATE mapcomm_prepare_map_lib mapcomm_app mapcomm_io mapcomm_core)
target_compile_definitions(mapcomm-prepare-map PRIVATE MAPCOMM_VERSION="${PROJECT_VERSION}")
