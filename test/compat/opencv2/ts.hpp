// Stand-in for OpenCV's test framework header (opencv2/ts.hpp) so that the module's test sources
// build on plain GoogleTest; Debian's OpenCV packages do not ship the ts module. Only the names
// the tests use are provided.
#ifndef TRILATERAL_TEST_COMPAT_TS_HPP
#define TRILATERAL_TEST_COMPAT_TS_HPP

#include <gtest/gtest.h>
#include "opencv2/core.hpp"

namespace opencv_test {
using namespace cv;
using namespace testing;
} // namespace opencv_test

#define CV_TEST_MAIN(resourcesubdir, ...) \
    int main(int argc, char** argv) \
    { \
        ::testing::InitGoogleTest(&argc, argv); \
        return RUN_ALL_TESTS(); \
    }

#endif
