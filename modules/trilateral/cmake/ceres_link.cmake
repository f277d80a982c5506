# The Ceres target the module links, for both builds. Debian's CeresConfig.cmake imports
# Ceres::ceres as the static libceres.a, which copies Ceres into the module and makes glog,
# gflags, SuiteSparse, CXSparse, LAPACK and BLAS direct dependencies of libopencv_trilateral.
# Debian also ships the shared libceres.so (libceres3), which carries those dependencies itself:
# where the imported library is a static archive with a shared library beside it, the module
# links the shared one, with Ceres::ceres's include folders and the libraries its public headers
# use (Eigen, glog). Elsewhere (a Ceres built from source, shared or static) Ceres::ceres is used
# as it is.
#
# trilateral_ceres_target(<out_var>): sets <out_var> to the target to link, in the caller's scope.
function(trilateral_ceres_target out_var)
  set(${out_var} Ceres::ceres PARENT_SCOPE)
  get_target_property(type Ceres::ceres TYPE)
  if(NOT type STREQUAL "STATIC_LIBRARY" OR TARGET trilateral_ceres_shared)
    if(TARGET trilateral_ceres_shared)
      set(${out_var} trilateral_ceres_shared PARENT_SCOPE)
    endif()
    return()
  endif()
  set(location "")
  foreach(prop IMPORTED_LOCATION_RELEASE IMPORTED_LOCATION_RELWITHDEBINFO IMPORTED_LOCATION IMPORTED_LOCATION_NOCONFIG)
    get_target_property(location Ceres::ceres ${prop})
    if(location)
      break()
    endif()
  endforeach()
  if(NOT location MATCHES "\\.a$")
    return()
  endif()
  get_filename_component(dir "${location}" DIRECTORY)
  get_filename_component(name "${location}" NAME_WE)
  set(shared "${dir}/${name}${CMAKE_SHARED_LIBRARY_SUFFIX}")
  if(NOT EXISTS "${shared}")
    return()
  endif()
  get_target_property(includes Ceres::ceres INTERFACE_INCLUDE_DIRECTORIES)
  add_library(trilateral_ceres_shared INTERFACE IMPORTED GLOBAL)
  set(header_deps "")
  foreach(dep Eigen3::Eigen glog::glog Threads::Threads)
    if(TARGET ${dep})
      list(APPEND header_deps ${dep})
    endif()
  endforeach()
  set_target_properties(trilateral_ceres_shared PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${includes}"
    INTERFACE_LINK_LIBRARIES "${shared};${header_deps}")
  message(STATUS "trilateral: linking the shared Ceres ${shared} (Ceres::ceres imports ${location})")
  set(${out_var} trilateral_ceres_shared PARENT_SCOPE)
endfunction()
