// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

#ifndef OPENCV_TRILATERAL_TEST_PRECOMP_HPP
#define OPENCV_TRILATERAL_TEST_PRECOMP_HPP

// Inside OpenCV's build this is OpenCV's test framework; in the standalone build the shim in
// test/compat provides the same names on plain GoogleTest.
#include "opencv2/ts.hpp"
#include "opencv2/core.hpp"
#include "opencv2/imgproc.hpp"
#include "opencv2/imgcodecs.hpp"
#include "opencv2/core/utils/filesystem.hpp"
#include "opencv2/trilateral.hpp"
#include "../src/stages.hpp"   // the stages as units: internal, exported for the tests

#include <cstdlib>
#include <sstream>
#include <string>
#if defined(__linux__)
#include <unistd.h>
#endif

#ifndef GTEST_SKIP
// OpenCV 4.6 bundles a GoogleTest without GTEST_SKIP; its test macros skip a test that throws
// cvtest::SkipTestException. Same use as GoogleTest's: GTEST_SKIP() << "reason";
namespace opencv_test {
struct SkipMessage
{
    std::ostringstream text;
    template<typename T> SkipMessage& operator<<(const T& v) { text << v; return *this; }
};
struct SkipThrower
{
    void operator=(const SkipMessage& m) const { throw cvtest::SkipTestException(m.text.str()); }
};
} // namespace opencv_test
#define GTEST_SKIP() ::opencv_test::SkipThrower() = ::opencv_test::SkipMessage()
#endif

// GoogleTest 1.10 renamed test cases to test suites and deprecated the old macro; OpenCV 4.6's
// bundled copy has only the old one.
#ifdef INSTANTIATE_TEST_SUITE_P
#define TRILATERAL_INSTANTIATE_TEST_SUITE_P INSTANTIATE_TEST_SUITE_P
#else
#define TRILATERAL_INSTANTIATE_TEST_SUITE_P INSTANTIATE_TEST_CASE_P
#endif

namespace opencv_test {
using namespace cv::trilateral;

//! Folder with the evaluation data; empty when it is not there (tests that need it skip).
inline std::string sharedDataDir()
{
    const char* env = std::getenv("TRILATERAL_SHARED_DIR");
    std::string dir = env ? env : "";
#ifdef TRILATERAL_SHARED_DIR
    if (dir.empty())
        dir = TRILATERAL_SHARED_DIR;
#endif
    if (!dir.empty() && !cv::utils::fs::exists(dir + "/data"))
        dir.clear();
    return dir;
}

//! The running test binary's path, for tests that run it again in a child process; empty where it
//! cannot be found (it is read from /proc/self/exe, Linux only).
inline std::string selfExecutable()
{
#if defined(__linux__)
    char exe[4096];
    const ssize_t len = readlink("/proc/self/exe", exe, sizeof(exe) - 1);
    if (len > 0)
        return std::string(exe, (size_t)len);
#endif
    return std::string();
}
} // namespace opencv_test

#endif
