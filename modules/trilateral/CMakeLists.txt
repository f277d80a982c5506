# The trilateral module. Two ways in:
#  - inside OpenCV's build, with -DOPENCV_EXTRA_MODULES_PATH=<repo>/modules (ocv_define_module);
#  - standalone, from the repository's top-level CMakeLists.txt against an installed OpenCV.
set(TRILATERAL_SHARED_DIR "${CMAKE_CURRENT_LIST_DIR}/../../../shared" CACHE PATH
    "Folder with the evaluation data (data/hdr, data/mesh); tests that need it are skipped when absent")

if(COMMAND ocv_define_module)
  set(the_description "Trilateral filter (Choudhury and Tumblin 2003) and its applications")
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  # The tap loops, once per instruction set of CPU_DISPATCH, chosen at run time (kernels.dispatch.cpp).
  ocv_add_dispatched_file(kernels SSE2 AVX2 AVX512_SKX)
  ocv_define_module(trilateral opencv_core opencv_imgproc opencv_photo WRAP python)
  # Optional: the Ceres solver for the mesh filter's least-squares vertex update.
  find_package(Ceres QUIET)
  if(Ceres_FOUND)
    ocv_target_link_libraries(${the_module} PRIVATE Ceres::ceres)
    ocv_target_compile_definitions(${the_module} PRIVATE HAVE_CERES)
  else()
    message(STATUS "trilateral: Ceres not found, the mesh filter's Ceres vertex update is disabled (Debian: libceres-dev)")
  endif()
  foreach(t opencv_test_trilateral opencv_perf_trilateral)
    if(TARGET ${t})
      target_compile_definitions(${t} PRIVATE "TRILATERAL_SHARED_DIR=\"${TRILATERAL_SHARED_DIR}\"")
    endif()
  endforeach()
  return()
endif()

file(GLOB trilateral_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_LIST_DIR}/src/*.cpp")
file(GLOB trilateral_headers CONFIGURE_DEPENDS "${CMAKE_CURRENT_LIST_DIR}/include/opencv2/*.hpp"
                             "${CMAKE_CURRENT_LIST_DIR}/include/opencv2/trilateral/*.hpp")
add_library(opencv_trilateral SHARED ${trilateral_sources} ${trilateral_headers})
target_include_directories(opencv_trilateral
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_LIST_DIR}/include> $<INSTALL_INTERFACE:include/opencv4>
  PRIVATE ${CMAKE_CURRENT_LIST_DIR}/src)
target_link_libraries(opencv_trilateral PUBLIC opencv_core opencv_imgproc opencv_photo)
# As in OpenCV's own modules: CV_EXPORTS marks the public API, everything else is hidden.
target_compile_definitions(opencv_trilateral PRIVATE CVAPI_EXPORTS)
set_target_properties(opencv_trilateral PROPERTIES
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
# Optional: the Ceres solver for the mesh filter's least-squares vertex update.
find_package(Ceres QUIET)
if(Ceres_FOUND)
  target_link_libraries(opencv_trilateral PRIVATE Ceres::ceres)
  target_compile_definitions(opencv_trilateral PRIVATE HAVE_CERES)
else()
  message(STATUS "trilateral: Ceres not found, the mesh filter's Ceres vertex update is disabled (Debian: libceres-dev)")
endif()
# The tap loops, once per instruction set, chosen at run time (kernels.dispatch.cpp), as in OpenCV.
include("${CMAKE_CURRENT_LIST_DIR}/cmake/dispatch.cmake")
trilateral_add_dispatched_file(opencv_trilateral "${CMAKE_CURRENT_LIST_DIR}/src" kernels SSE2 AVX2 AVX512_SKX)
install(TARGETS opencv_trilateral LIBRARY DESTINATION lib ARCHIVE DESTINATION lib)
install(DIRECTORY "${CMAKE_CURRENT_LIST_DIR}/include/opencv2" DESTINATION include/opencv4)
