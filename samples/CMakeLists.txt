# Sample apps, built into build/bin.
function(trilateral_add_sample name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE opencv_trilateral opencv_imgcodecs opencv_imgproc opencv_photo opencv_core)
endfunction()

trilateral_add_sample(trilateral_filter)
trilateral_add_sample(trilateral_tonemap)

# The mesh sample reads and writes OBJ, OFF and PLY through OpenMesh (Debian: libopenmesh-dev).
find_package(OpenMesh QUIET)
if(TARGET OpenMeshCore)
  add_executable(trilateral_mesh trilateral_mesh.cpp mesh_io.cpp)
  target_link_libraries(trilateral_mesh PRIVATE opencv_trilateral opencv_core OpenMeshCore)
else()
  message(STATUS "OpenMesh not found: the trilateral_mesh sample is not built (Debian: libopenmesh-dev)")
endif()
