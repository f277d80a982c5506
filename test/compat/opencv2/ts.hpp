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

// OpenCV's ts.hpp makes these names unusable unqualified in opencv_test (cv:: and cvtest:: both
// have them); the same guard here makes the standalone build reject what OpenCV's would.
#define TRILATERAL_TEST_GUARD_SYMBOL(name) \
    class required_namespace_specification_here_for_symbol_ ## name {}; \
    using name = required_namespace_specification_here_for_symbol_ ## name;
TRILATERAL_TEST_GUARD_SYMBOL(norm)
TRILATERAL_TEST_GUARD_SYMBOL(add)
TRILATERAL_TEST_GUARD_SYMBOL(multiply)
TRILATERAL_TEST_GUARD_SYMBOL(divide)
TRILATERAL_TEST_GUARD_SYMBOL(transpose)
TRILATERAL_TEST_GUARD_SYMBOL(copyMakeBorder)
TRILATERAL_TEST_GUARD_SYMBOL(filter2D)
TRILATERAL_TEST_GUARD_SYMBOL(compare)
TRILATERAL_TEST_GUARD_SYMBOL(minMaxIdx)
TRILATERAL_TEST_GUARD_SYMBOL(threshold)
#undef TRILATERAL_TEST_GUARD_SYMBOL
} // namespace opencv_test

#define CV_TEST_MAIN(resourcesubdir, ...) \
    int main(int argc, char** argv) \
    { \
        ::testing::InitGoogleTest(&argc, argv); \
        return RUN_ALL_TESTS(); \
    }

#endif
