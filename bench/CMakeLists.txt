# The evaluation's peers (scripts/eval_mesh.py): this module's mesh filter beside a bilateral
# normal filter and OpenMesh's Laplacian smoother. Needs OpenMesh (Debian: libopenmesh-dev).
find_package(OpenMesh QUIET)
if(TARGET OpenMeshCore AND TARGET OpenMeshTools)
  add_executable(trilateral_mesh_peers mesh_peers.cpp ../samples/mesh_io.cpp)
  target_link_libraries(trilateral_mesh_peers PRIVATE opencv_trilateral opencv_core OpenMeshCore OpenMeshTools)
  # OpenMesh 9's property containers trip GCC 12's -Wmaybe-uninitialized in its own headers.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(trilateral_mesh_peers PRIVATE -Wno-maybe-uninitialized)
  endif()
endif()
