# The module's accuracy tests (modules/trilateral/test) on plain GoogleTest, for the standalone
# build; compat/opencv2/ts.hpp stands in for OpenCV's ts module, which Debian does not package.
find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB test_sources CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/modules/trilateral/test/*.cpp")
add_executable(opencv_test_trilateral ${test_sources})
target_include_directories(opencv_test_trilateral PRIVATE "${CMAKE_CURRENT_LIST_DIR}/compat")
target_link_libraries(opencv_test_trilateral PRIVATE opencv_trilateral opencv_imgproc opencv_imgcodecs opencv_photo opencv_core GTest::gtest)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(opencv_test_trilateral PRIVATE -Wall -Wextra)
endif()
target_compile_definitions(opencv_test_trilateral PRIVATE "TRILATERAL_SHARED_DIR=\"${TRILATERAL_SHARED_DIR}\"")
gtest_discover_tests(opencv_test_trilateral DISCOVERY_MODE PRE_TEST)

# The OpenCL path once more on a CPU device (Debian's PoCL, scripts/install_deps.sh), which
# OpenCV does not pick by default; a failing OpenCL path is an error here, not a fall-back.
# Without an OpenCL device the tests skip with a message.
add_test(NAME opencl_cpu_device COMMAND opencv_test_trilateral "--gtest_filter=Trilateral_OpenCL.*")
set_tests_properties(opencl_cpu_device PROPERTIES
  ENVIRONMENT "OPENCV_OPENCL_DEVICE=:CPU:;OPENCV_TRILATERAL_OPENCL_STRICT=1")

# Install into a temporary prefix, then build and run a downstream program with find_package and
# with pkg-config, import the Python package from the prefix, and embed the module with
# add_subdirectory and FetchContent (test/downstream).
set(trilateral_test_python "")
if(TARGET _opencv_trilateral)
  get_directory_property(trilateral_test_python DIRECTORY "${PROJECT_SOURCE_DIR}/python" DEFINITION python)
endif()
add_test(NAME install_downstream
         COMMAND bash "${CMAKE_CURRENT_LIST_DIR}/downstream/run.sh" "${CMAKE_BINARY_DIR}" "${trilateral_test_python}")

# The sample apps' command-line errors: unknown flags, bad values, unwritable outputs, malformed
# mesh files (test/samples_command_line.sh).
if(TARGET trilateral_mesh)
  add_test(NAME samples_command_line
           COMMAND bash "${CMAKE_CURRENT_LIST_DIR}/samples_command_line.sh" "$<TARGET_FILE_DIR:trilateral_filter>"
                   "${PROJECT_SOURCE_DIR}/samples/data/studio_small_03_1k.hdr")
endif()

# The API reference builds with no doxygen warning (scripts/check_docs.sh).
find_program(TRILATERAL_DOXYGEN doxygen)
if(TRILATERAL_DOXYGEN)
  add_test(NAME doc_warnings COMMAND bash "${PROJECT_SOURCE_DIR}/scripts/check_docs.sh" "${CMAKE_BINARY_DIR}/doc-check")
else()
  message(STATUS "doxygen not found: the doc_warnings test is not registered (scripts/install_deps.sh installs doxygen)")
endif()
