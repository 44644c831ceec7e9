# mapcomm-replay: GIF through giflib (Debian libgif-dev; OpenCV 4.6 has no GIF writer), MP4
# through the ffmpeg program.
find_package(GIF REQUIRED)
add_executable(mapcomm-replay main.cpp RunFolder.cpp AnimationWriter.cpp)
target_link_libraries(mapcomm-replay PRIVATE mapcomm_app mapcomm_view GIF::GIF nlohmann_json::nlohmann_json)
