# Standalone build of the trilateral module against an installed OpenCV (>= 4.5), with the
# sample apps in build/bin and the tests on GoogleTest, registered with CTest.
#   cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release && cmake --build build
# For the build inside OpenCV's own tree see README.md (modules/trilateral is a contrib module).
cmake_minimum_required(VERSION 3.16)
project(opencv_trilateral VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  add_compile_options(-Wall -Wextra)
endif()

find_package(OpenCV 4.5 REQUIRED COMPONENTS core imgproc imgcodecs photo)

include(CTest)
add_subdirectory(modules/trilateral)
add_subdirectory(samples)
if(BUILD_TESTING)
  add_subdirectory(test)
endif()
# libFuzzer targets (clang): scripts/run_sanitized.sh turns this on.
option(TRILATERAL_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (needs clang)" OFF)
if(TRILATERAL_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
