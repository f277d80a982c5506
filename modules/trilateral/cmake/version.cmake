# The version of the standalone package (CMake package config and pkg-config file). The shared
# library itself is named after the OpenCV it is built against, as contrib modules are (see
# CMakeLists.txt), so that the standalone and the OpenCV build give the same soname.
set(OPENCV_TRILATERAL_VERSION 0.1.0)
