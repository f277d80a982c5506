# The Python binding of the standalone build (pybind11, Debian: pybind11-dev): the package
# opencv_trilateral, for the cv2 and numpy of an installed Python (Debian: python3-opencv,
# python3-numpy), with no OpenCV rebuild. Build tree: PYTHONPATH=<build>/python; install:
# <prefix>/${OPENCV_TRILATERAL_PYTHON_INSTALL_DIR}.

# The interpreter: the one given, else the first of /usr/bin/python3 and the python3 on PATH that
# imports numpy and cv2 (another python3 on PATH, without them, is not the one to build for).
set(OPENCV_TRILATERAL_PYTHON "" CACHE FILEPATH "Python the binding is built for (needs numpy and cv2); empty: look for one")
set(python "${OPENCV_TRILATERAL_PYTHON}")
if(NOT python)
  find_program(TRILATERAL_PATH_PYTHON3 NAMES python3)
  foreach(candidate /usr/bin/python3 ${TRILATERAL_PATH_PYTHON3})
    if(EXISTS "${candidate}")
      execute_process(COMMAND "${candidate}" -c "import numpy, cv2" RESULT_VARIABLE failed OUTPUT_QUIET ERROR_QUIET)
      if(NOT failed)
        set(python "${candidate}")
        break()
      endif()
    endif()
  endforeach()
endif()
if(NOT python)
  message(STATUS "trilateral: no python3 that imports numpy and cv2: the Python binding is not built (Debian: python3-numpy python3-opencv)")
  return()
endif()
set(Python_EXECUTABLE "${python}")
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "trilateral: pybind11 not found: the Python binding is not built (Debian: pybind11-dev)")
  return()
endif()

# <prefix>/lib/pythonX.Y/dist-packages on Debian (site-packages elsewhere): the folder that
# Debian's python3 searches under /usr/local, and a PYTHONPATH entry for any other prefix;
# lib/python3/dist-packages for the prefix /usr.
execute_process(COMMAND "${python}" -c
  "import site, sys; d = 'dist-packages' if any(p.endswith('dist-packages') for p in site.getsitepackages()) else 'site-packages'; print('lib/python%d.%d/%s' % (sys.version_info[0], sys.version_info[1], d))"
  OUTPUT_VARIABLE default_dir OUTPUT_STRIP_TRAILING_WHITESPACE)
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr" AND default_dir MATCHES "dist-packages$")
  set(default_dir "lib/python3/dist-packages")   # Debian's own packages' folder under /usr
endif()
set(OPENCV_TRILATERAL_PYTHON_INSTALL_DIR "${default_dir}" CACHE STRING "Install folder of the Python package, relative to the prefix")
message(STATUS "trilateral: Python binding for ${python}, installed into <prefix>/${OPENCV_TRILATERAL_PYTHON_INSTALL_DIR}")

set(package_dir "${CMAKE_BINARY_DIR}/python/opencv_trilateral")
# pybind11 links a module with -flto unless this is defined; a one-file binding gains nothing
# from it, and GCC's link-time step then notes in every build log that it runs serially.
set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)
pybind11_add_module(_opencv_trilateral MODULE src/opencv_trilateral_python.cpp)
target_link_libraries(_opencv_trilateral PRIVATE opencv_trilateral opencv_photo opencv_core)
target_compile_features(_opencv_trilateral PRIVATE cxx_std_17)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(_opencv_trilateral PRIVATE -Wall -Wextra)
endif()
include(GNUInstallDirs)
file(RELATIVE_PATH package_to_lib "/prefix/${OPENCV_TRILATERAL_PYTHON_INSTALL_DIR}/opencv_trilateral" "/prefix/${CMAKE_INSTALL_LIBDIR}")
set_target_properties(_opencv_trilateral PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY "${package_dir}"
  INSTALL_RPATH "$ORIGIN/${package_to_lib}")
# The pure-Python part beside the extension, so that the build tree is importable.
set(package_sources "${CMAKE_CURRENT_SOURCE_DIR}/opencv_trilateral/__init__.py")
add_custom_command(TARGET _opencv_trilateral POST_BUILD
  COMMAND "${CMAKE_COMMAND}" -E copy_if_different ${package_sources} "${package_dir}/"
  COMMENT "Python package opencv_trilateral in ${CMAKE_BINARY_DIR}/python")
set_property(TARGET _opencv_trilateral APPEND PROPERTY LINK_DEPENDS ${package_sources})
if(OPENCV_TRILATERAL_INSTALL)
  install(TARGETS _opencv_trilateral LIBRARY DESTINATION "${OPENCV_TRILATERAL_PYTHON_INSTALL_DIR}/opencv_trilateral")
  install(FILES ${package_sources} DESTINATION "${OPENCV_TRILATERAL_PYTHON_INSTALL_DIR}/opencv_trilateral")
endif()

# Tests: the module's own Python tests (modules/trilateral/misc/python/test, written for
# cv2.trilateral in OpenCV's build) run on this package, and the binding's own tests.
if(OPENCV_TRILATERAL_BUILD_TESTS AND BUILD_TESTING)
  add_test(NAME python_binding
           COMMAND "${python}" "${CMAKE_CURRENT_SOURCE_DIR}/test/run_tests.py" -v
           WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(python_binding PROPERTIES ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python")
endif()
