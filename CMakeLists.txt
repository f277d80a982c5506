# Standalone build of the trilateral module against an installed OpenCV (>= 4.5): the library, its
# install rules and packages (CMake config, pkg-config), the Python binding, the sample apps in
# build/bin and the tests on GoogleTest, registered with CTest.
#   cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release && cmake --build build
# From another project (add_subdirectory or FetchContent) only the library and the alias target
# opencv_trilateral::opencv_trilateral are built unless the OPENCV_TRILATERAL_BUILD_* options say
# otherwise. For the build inside OpenCV's own tree see README.md (modules/trilateral is a contrib
# module).
cmake_minimum_required(VERSION 3.16)
include("${CMAKE_CURRENT_LIST_DIR}/modules/trilateral/cmake/version.cmake")
project(opencv_trilateral VERSION ${OPENCV_TRILATERAL_VERSION} LANGUAGES CXX)

if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(trilateral_top_level ON)
else()
  set(trilateral_top_level OFF)
endif()
option(OPENCV_TRILATERAL_BUILD_SAMPLES "Build (and install) the sample apps" ${trilateral_top_level})
option(OPENCV_TRILATERAL_BUILD_TESTS "Build the tests and register them with CTest" ${trilateral_top_level})
option(OPENCV_TRILATERAL_BUILD_PYTHON "Build the Python binding (pybind11) when pybind11 and a Python with numpy are found" ${trilateral_top_level})

if(trilateral_top_level)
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
endif()

set(trilateral_opencv_modules core imgproc photo)
if(OPENCV_TRILATERAL_BUILD_SAMPLES OR OPENCV_TRILATERAL_BUILD_TESTS)
  list(APPEND trilateral_opencv_modules imgcodecs)
endif()
find_package(OpenCV 4.5 REQUIRED COMPONENTS ${trilateral_opencv_modules})

if(OPENCV_TRILATERAL_BUILD_TESTS)
  include(CTest)
endif()
add_subdirectory(modules/trilateral)
if(OPENCV_TRILATERAL_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(OPENCV_TRILATERAL_BUILD_SAMPLES)
  add_subdirectory(samples)
  add_subdirectory(bench)
endif()
if(OPENCV_TRILATERAL_BUILD_TESTS AND BUILD_TESTING)
  add_subdirectory(test)
endif()
# libFuzzer targets (clang): scripts/run_sanitized.sh turns this on.
option(TRILATERAL_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (needs clang)" OFF)
if(TRILATERAL_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
