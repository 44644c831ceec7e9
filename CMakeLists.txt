cmake_minimum_required(VERSION 3.16)
project(mapcomm VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(MAPCOMM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(MAPCOMM_BUILD_BENCH "Build the Google Benchmark programs" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)

add_compile_options(-Wall -Wextra)

add_subdirectory(common)
foreach(part idl transport app actor sensor tools)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)  # TODO(lead): drop the guard once all exist
    add_subdirectory(${part})
  endif()
endforeach()

if(MAPCOMM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MAPCOMM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
