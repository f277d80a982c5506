// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The scratch pool (src/scratch_pool.hpp): it keeps the filters' buffers between calls within its
// limit, a reused buffer's old contents never reach a result, and a bad limit is an error.

#include "test_precomp.hpp"

#include <thread>

namespace opencv_test { namespace {

//! Restores the pool's limit when a test ends.
struct LimitGuard
{
    const size_t saved = stages::scratchPoolLimit();
    ~LimitGuard() { stages::setScratchPoolLimit(saved); }
};

Mat randomImage(Size size, int type, uint64 seed)
{
    Mat m(size, type);
    RNG rng(seed);
    rng.fill(m, RNG::UNIFORM, 0.0, 1.0);
    GaussianBlur(m, m, Size(0, 0), 2.0);   // some structure, so that the regions vary
    return m;
}

TEST(Trilateral_ScratchPool, keeps_buffers_between_calls_within_its_limit)
{
    LimitGuard guard;
    const Mat a = randomImage(Size(96, 80), CV_32FC3, 1), b = randomImage(Size(96, 80), CV_32FC3, 2);
    stages::setScratchPoolLimit(0);
    EXPECT_EQ(stages::scratchPoolHeldBytes(), 0u);
    Mat fresh;
    trilateralFilter(b, fresh, 3.0);
    EXPECT_EQ(stages::scratchPoolHeldBytes(), 0u) << "a limit of 0 keeps nothing";

    // With room, the pool keeps the buffers of a call: at least the source's planar copy.
    stages::setScratchPoolLimit((size_t)64 << 20);
    Mat first, reused;
    trilateralFilter(a, first, 3.0);
    const size_t held = stages::scratchPoolHeldBytes();
    EXPECT_GE(held, a.total() * a.elemSize());
    EXPECT_LE(held, (size_t)64 << 20);
    // The next call gets buffers that hold the last call's values: the result is the one from
    // fresh memory, bit for bit.
    trilateralFilter(b, reused, 3.0);
    EXPECT_EQ(cv::norm(reused, fresh, NORM_INF), 0.0);
    EXPECT_EQ(stages::scratchPoolHeldBytes(), held) << "the same sizes take the same buffers";

    // A lower limit frees what lies beyond it at once, and bounds what later calls leave.
    stages::setScratchPoolLimit(a.total() * a.elemSize());
    EXPECT_LE(stages::scratchPoolHeldBytes(), a.total() * a.elemSize());
    trilateralFilter(a, reused, 3.0);
    EXPECT_LE(stages::scratchPoolHeldBytes(), a.total() * a.elemSize());
    EXPECT_EQ(cv::norm(reused, first, NORM_INF), 0.0);
}

TEST(Trilateral_ScratchPool, calls_from_several_threads_get_their_own_buffers)
{
    // Four threads filter four images of two sizes, each three times, through one pool: a block
    // handed to two calls at once would mix their values.
    LimitGuard guard;
    stages::setScratchPoolLimit((size_t)64 << 20);
    const int T = 4;
    std::vector<Mat> src(T), expected(T), got(T);
    for (int i = 0; i < T; i++)
    {
        src[i] = randomImage(i % 2 ? Size(90, 70) : Size(64, 96), CV_32FC3, 10 + i);
        trilateralFilter(src[i], expected[i], 2.0);
    }
    std::vector<std::thread> threads;
    std::vector<int> bad(T, 0);
    for (int i = 0; i < T; i++)
        threads.emplace_back([&, i] {
            for (int r = 0; r < 3; r++)
            {
                trilateralFilter(src[i], got[i], 2.0);
                bad[i] += cv::norm(got[i], expected[i], NORM_INF) != 0.0;
            }
        });
    for (std::thread& t : threads)
        t.join();
    for (int i = 0; i < T; i++)
        EXPECT_EQ(bad[i], 0) << "thread " << i;
}

TEST(Trilateral_ScratchPool, DISABLED_child_filters_an_image)
{
    // Run by bad_limit_variable_is_an_error with OPENCV_TRILATERAL_BUFFERPOOL_LIMIT set: exits
    // with 0 only when the filter throws a cv::Exception that names the variable.
    Mat dst;
    try
    {
        trilateralFilter(randomImage(Size(32, 24), CV_32FC1, 3), dst, 2.0);
    }
    catch (const cv::Exception& e)
    {
        ASSERT_NE(e.msg.find("OPENCV_TRILATERAL_BUFFERPOOL_LIMIT"), std::string::npos) << e.msg;
        return;
    }
    FAIL() << "no cv::Exception";
}

TEST(Trilateral_ScratchPool, bad_limit_variable_is_an_error)
{
    const std::string self = selfExecutable();
    if (self.empty())
        GTEST_SKIP() << "runs the test binary again, which it finds through /proc/self/exe (Linux only)";
    for (const char* value : { "lots", "64MB", "-5", "12 " })
    {
        const std::string cmd = cv::format("OPENCV_TRILATERAL_BUFFERPOOL_LIMIT='%s' '%s' "
                                           "--gtest_filter=Trilateral_ScratchPool.DISABLED_child_filters_an_image "
                                           "--gtest_also_run_disabled_tests > /dev/null 2>&1", value, self.c_str());
        EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
    }
    // A number of bytes is taken.
    const std::string ok = cv::format("OPENCV_TRILATERAL_BUFFERPOOL_LIMIT=1048576 '%s' "
                                      "--gtest_filter=Trilateral_ScratchPool.DISABLED_child_filters_an_image "
                                      "--gtest_also_run_disabled_tests > /dev/null 2>&1", self.c_str());
    EXPECT_NE(std::system(ok.c_str()), 0) << "a valid limit made the filter throw: " << ok;
}

}} // namespace
