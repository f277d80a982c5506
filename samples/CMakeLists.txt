# Sample apps, built into build/bin and installed into <prefix>/bin (they find the library in
# <prefix>/<libdir> through a relative RPATH).
include(GNUInstallDirs)
file(RELATIVE_PATH trilateral_bin_to_lib "/prefix/${CMAKE_INSTALL_BINDIR}" "/prefix/${CMAKE_INSTALL_LIBDIR}")

function(trilateral_add_sample name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE opencv_trilateral opencv_imgcodecs opencv_imgproc opencv_photo opencv_core)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${name} PRIVATE -Wall -Wextra)
  endif()
  set_target_properties(${name} PROPERTIES INSTALL_RPATH "$ORIGIN/${trilateral_bin_to_lib}")
  if(OPENCV_TRILATERAL_INSTALL)
    install(TARGETS ${name} RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
  endif()
endfunction()

trilateral_add_sample(trilateral_filter trilateral_filter.cpp)
trilateral_add_sample(trilateral_tonemap trilateral_tonemap.cpp)
trilateral_add_sample(trilateral_bench trilateral_bench.cpp)

# The mesh sample reads and writes OBJ, OFF and PLY through OpenMesh (Debian: libopenmesh-dev).
find_package(OpenMesh QUIET)
if(TARGET OpenMeshCore)
  trilateral_add_sample(trilateral_mesh trilateral_mesh.cpp mesh_io.cpp)
  target_link_libraries(trilateral_mesh PRIVATE OpenMeshCore)
else()
  message(STATUS "OpenMesh not found: the trilateral_mesh sample is not built (Debian: libopenmesh-dev)")
endif()
