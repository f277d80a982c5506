# The module's accuracy tests (modules/trilateral/test) on plain GoogleTest, for the standalone
# build; compat/opencv2/ts.hpp stands in for OpenCV's ts module, which Debian does not package.
find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB test_sources CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/modules/trilateral/test/*.cpp")
add_executable(opencv_test_trilateral ${test_sources})
target_include_directories(opencv_test_trilateral PRIVATE "${CMAKE_CURRENT_LIST_DIR}/compat")
target_link_libraries(opencv_test_trilateral PRIVATE opencv_trilateral opencv_imgproc opencv_imgcodecs opencv_photo opencv_core GTest::gtest)
target_compile_definitions(opencv_test_trilateral PRIVATE "TRILATERAL_SHARED_DIR=\"${TRILATERAL_SHARED_DIR}\"")
gtest_discover_tests(opencv_test_trilateral DISCOVERY_MODE PRE_TEST)
