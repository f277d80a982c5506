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
  foreach(t opencv_test_trilateral opencv_perf_trilateral)
    if(TARGET ${t})
      target_compile_definitions(${t} PRIVATE "TRILATERAL_SHARED_DIR=\"${TRILATERAL_SHARED_DIR}\"")
    endif()
  endforeach()
  return()
endif()


# --- Standalone: the library, its install rules, and its CMake and pkg-config packages. ---------
# Also works on its own, from a parent project's add_subdirectory(<repo>/modules/trilateral).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
include("${CMAKE_CURRENT_LIST_DIR}/cmake/version.cmake")
if(NOT TARGET opencv_photo)
  find_package(OpenCV 4.5 REQUIRED COMPONENTS core imgproc photo)
endif()
option(OPENCV_TRILATERAL_INSTALL "Install the trilateral library, headers and packages" ON)

file(GLOB trilateral_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_LIST_DIR}/src/*.cpp")
file(GLOB trilateral_headers CONFIGURE_DEPENDS "${CMAKE_CURRENT_LIST_DIR}/include/opencv2/*.hpp"
                             "${CMAKE_CURRENT_LIST_DIR}/include/opencv2/trilateral/*.hpp")
add_library(opencv_trilateral SHARED ${trilateral_sources} ${trilateral_headers})
add_library(opencv_trilateral::opencv_trilateral ALIAS opencv_trilateral)
target_include_directories(opencv_trilateral
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_LIST_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/opencv4>
  PRIVATE ${CMAKE_CURRENT_LIST_DIR}/src)
target_link_libraries(opencv_trilateral PUBLIC opencv_core opencv_imgproc opencv_photo)
target_compile_features(opencv_trilateral PRIVATE cxx_std_17)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(opencv_trilateral PRIVATE -Wall -Wextra)
endif()
# As in OpenCV's own modules: CV_EXPORTS marks the public API, everything else is hidden.
target_compile_definitions(opencv_trilateral PRIVATE CVAPI_EXPORTS)
# The OpenCL path (T-API): OpenCV's build embeds src/opencl/*.cl itself (ocv_define_module); here
# the same generated source, and the installed cvconfig.h that says whether OpenCV has OpenCL.
find_path(TRILATERAL_OPENCV_CVCONFIG_DIR cvconfig.h
  HINTS ${OpenCV_INCLUDE_DIRS} "/usr/include/${CMAKE_LIBRARY_ARCHITECTURE}/opencv4"
  PATH_SUFFIXES opencv2 NO_DEFAULT_PATH)
file(GLOB trilateral_cl_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_LIST_DIR}/src/opencl/*.cl")
if(TRILATERAL_OPENCV_CVCONFIG_DIR AND trilateral_cl_sources)
  set(cl_cpp "${CMAKE_CURRENT_BINARY_DIR}/opencl_kernels_trilateral.cpp")
  add_custom_command(OUTPUT "${cl_cpp}" "${CMAKE_CURRENT_BINARY_DIR}/opencl_kernels_trilateral.hpp"
    COMMAND "${CMAKE_COMMAND}" "-DCL_DIR=${CMAKE_CURRENT_LIST_DIR}/src/opencl" -DMODULE=trilateral
            "-DOUTPUT=${cl_cpp}" -P "${CMAKE_CURRENT_LIST_DIR}/cmake/embed_opencl.cmake"
    DEPENDS ${trilateral_cl_sources} "${CMAKE_CURRENT_LIST_DIR}/cmake/embed_opencl.cmake"
    COMMENT "Embedding the OpenCL kernels")
  target_sources(opencv_trilateral PRIVATE "${cl_cpp}")
  target_include_directories(opencv_trilateral PRIVATE "${CMAKE_CURRENT_BINARY_DIR}" "${TRILATERAL_OPENCV_CVCONFIG_DIR}")
  target_compile_definitions(opencv_trilateral PRIVATE TRILATERAL_HAVE_CVCONFIG)
else()
  message(STATUS "trilateral: OpenCV's cvconfig.h not found, the OpenCL path is not built")
endif()
# Named like OpenCV's modules (and like this module in OpenCV's build): libopencv_trilateral.so.4.6.0
# with the soname libopencv_trilateral.so.406 for OpenCV 4.6, since its ABI is that of the OpenCV
# it is built against (cv::Mat, cv::Ptr, cv::Algorithm in its interface).
string(LENGTH "${OpenCV_VERSION_MINOR}" minor_digits)
set(minor_2digits "${OpenCV_VERSION_MINOR}")
if(minor_digits EQUAL 1)
  set(minor_2digits "0${OpenCV_VERSION_MINOR}")
endif()
set_target_properties(opencv_trilateral PROPERTIES
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
  VERSION "${OpenCV_VERSION_MAJOR}.${OpenCV_VERSION_MINOR}.${OpenCV_VERSION_PATCH}"
  SOVERSION "${OpenCV_VERSION_MAJOR}${minor_2digits}")
if(OPENCV_TRILATERAL_INSTALL)
  set(config_dir "${CMAKE_INSTALL_LIBDIR}/cmake/opencv_trilateral")
  install(TARGETS opencv_trilateral EXPORT opencv_trilateralTargets
    LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
  install(DIRECTORY "${CMAKE_CURRENT_LIST_DIR}/include/opencv2" DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/opencv4")
  # find_package(opencv_trilateral CONFIG) -> opencv_trilateral::opencv_trilateral
  install(EXPORT opencv_trilateralTargets NAMESPACE opencv_trilateral:: DESTINATION "${config_dir}")
  set(OPENCV_TRILATERAL_OPENCV_VERSION "${OpenCV_VERSION_MAJOR}.${OpenCV_VERSION_MINOR}")
  configure_package_config_file("${CMAKE_CURRENT_LIST_DIR}/cmake/opencv_trilateralConfig.cmake.in"
    "${CMAKE_CURRENT_BINARY_DIR}/opencv_trilateralConfig.cmake" INSTALL_DESTINATION "${config_dir}")
  write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/opencv_trilateralConfigVersion.cmake"
    VERSION "${OPENCV_TRILATERAL_VERSION}" COMPATIBILITY SameMinorVersion)
  install(FILES "${CMAKE_CURRENT_BINARY_DIR}/opencv_trilateralConfig.cmake"
                "${CMAKE_CURRENT_BINARY_DIR}/opencv_trilateralConfigVersion.cmake" DESTINATION "${config_dir}")
  # pkg-config --cflags --libs opencv_trilateral; relocatable (paths relative to the .pc file).
  set(pc_dir "${CMAKE_INSTALL_LIBDIR}/pkgconfig")
  if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}")
    set(pc_prefix "${CMAKE_INSTALL_PREFIX}")
  else()
    file(RELATIVE_PATH pc_up "/prefix/${pc_dir}" "/prefix")
    string(REGEX REPLACE "/$" "" pc_up "${pc_up}")
    set(pc_prefix "\${pcfiledir}/${pc_up}")
  endif()
  foreach(d LIBDIR INCLUDEDIR)
    if(IS_ABSOLUTE "${CMAKE_INSTALL_${d}}")
      set(pc_${d} "${CMAKE_INSTALL_${d}}")
    else()
      set(pc_${d} "\${prefix}/${CMAKE_INSTALL_${d}}")
    endif()
  endforeach()
  configure_file("${CMAKE_CURRENT_LIST_DIR}/cmake/opencv_trilateral.pc.in"
                 "${CMAKE_CURRENT_BINARY_DIR}/opencv_trilateral.pc" @ONLY)
  install(FILES "${CMAKE_CURRENT_BINARY_DIR}/opencv_trilateral.pc" DESTINATION "${pc_dir}")
endif()
# The tap loops, once per instruction set, chosen at run time (kernels.dispatch.cpp), as in OpenCV.
include("${CMAKE_CURRENT_LIST_DIR}/cmake/dispatch.cmake")
trilateral_add_dispatched_file(opencv_trilateral "${CMAKE_CURRENT_LIST_DIR}/src" kernels SSE2 AVX2 AVX512_SKX)
