# The trilateral module. Two ways in:
#  - inside OpenCV's build, with -DOPENCV_EXTRA_MODULES_PATH=<repo>/modules (ocv_define_module);
#  - standalone, from the repository's top-level CMakeLists.txt against an installed OpenCV.
set(TRILATERAL_SHARED_DIR "${CMAKE_CURRENT_LIST_DIR}/../../../shared" CACHE PATH
    "Folder with the evaluation data (data/hdr, data/mesh); tests that need it are skipped when absent")
include("${CMAKE_CURRENT_LIST_DIR}/cmake/kernel_isa_flags.cmake")
trilateral_set_kernel_isa_flags("${CMAKE_CURRENT_LIST_DIR}/src")

if(COMMAND ocv_define_module)
  set(the_description "Trilateral filter (Choudhury and Tumblin 2003) and its applications")
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  ocv_define_module(trilateral opencv_core opencv_imgproc opencv_photo WRAP python)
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
install(TARGETS opencv_trilateral LIBRARY DESTINATION lib ARCHIVE DESTINATION lib)
install(DIRECTORY "${CMAKE_CURRENT_LIST_DIR}/include/opencv2" DESTINATION include/opencv4)
