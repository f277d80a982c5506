// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The OpenCL path (cv::UMat in and out) against the CPU path. Skipped where OpenCV has no OpenCL
// device; the standalone build runs these tests once more on Debian's PoCL CPU driver
// (OPENCV_OPENCL_DEVICE=:CPU:, with OPENCV_TRILATERAL_OPENCL_STRICT=1 so that a failing OpenCL
// path is an error, not a silent fall-back to the CPU path).

#include "test_precomp.hpp"
#include "opencv2/core/ocl.hpp"

namespace opencv_test { namespace {

bool haveDevice()
{
    return cv::ocl::haveOpenCL() && cv::ocl::useOpenCL();
}

#define TRILATERAL_REQUIRE_OPENCL() \
    if (!haveDevice()) \
        GTEST_SKIP() << "no OpenCL device (with PoCL: OPENCV_OPENCL_DEVICE=:CPU:)"

//! Piecewise-planar image with steps and noise: regions of every size. Values in [0, 1].
Mat scene(Size size, int channels, uint64 seed)
{
    Mat m(size, CV_32FC(channels));
    RNG rng(seed);
    for (int y = 0; y < size.height; y++)
        for (int x = 0; x < size.width; x++)
        {
            const float u = (x + 0.5f) / size.width, v = (y + 0.5f) / size.height;
            const int piece = (int)std::floor((u + 2 * v) * 2.5f);
            for (int c = 0; c < channels; c++)
                m.ptr<float>(y)[x * channels + c] = 0.3f + 0.2f * (piece % 3) + (piece % 2 ? 0.3f : -0.2f) * u +
                                                   0.1f * v + 0.05f * c + (float)rng.gaussian(0.02);
        }
    return m;
}

/* The tolerance: both paths take the same parameters, taps and order of sums, with different
compilers of the exp() polynomial and of the sums; a difference of rounding can move a sample's
region across a stack level, so the regions must agree at 99.5% of the samples and the results
within 1e-5 of the value range where they do (on PoCL they agree everywhere to about 1e-7). */
void expectAgrees(const Mat& src, double sigma, bool fast)
{
    SCOPED_TRACE(cv::format("%s %dx%d sigma %g fast %d", typeToString(src.type()).c_str(), src.cols, src.rows,
                            sigma, (int)fast));
    Ptr<TrilateralFilter> f = createTrilateralFilter(sigma);
    f->setFast(fast);
    Mat cpu, cpuRadius;
    f->filter(src, cpu);
    f->getRegionRadius(cpuRadius);
    const TrilateralParams pc = f->getUsedParams();
    UMat usrc = src.getUMat(ACCESS_READ), udst, uradius, ugrad;
    f->filter(usrc, udst);
    f->getRegionRadius(uradius);
    f->getSmoothedGradient(ugrad);
    const TrilateralParams po = f->getUsedParams();
    EXPECT_EQ(pc.sigmaGradient, po.sigmaGradient);
    EXPECT_EQ(pc.noiseSigma, po.noiseSigma);
    const Mat gpu = udst.getMat(ACCESS_READ), gpuRadius = uradius.getMat(ACCESS_READ);
    ASSERT_EQ(gpu.type(), src.type());
    ASSERT_EQ(gpu.size(), src.size());
    ASSERT_EQ(gpuRadius.type(), CV_32SC1);
    EXPECT_EQ(ugrad.type(), CV_32FC(2 * src.channels()));
    double mn, mx;
    minMaxLoc(src.reshape(1), &mn, &mx);
    Mat a, b;
    cpu.convertTo(a, CV_64F);
    gpu.convertTo(b, CV_64F);
    const int C = src.channels();
    int agree = 0;
    double worst = 0;
    for (int y = 0; y < src.rows; y++)
        for (int x = 0; x < src.cols; x++)
        {
            if (cpuRadius.at<int>(y, x) != gpuRadius.at<int>(y, x))
                continue;
            agree++;
            for (int c = 0; c < C; c++)
            {
                const double p = a.ptr<double>(y)[x * C + c], q = b.ptr<double>(y)[x * C + c];
                if (cvIsNaN(p) != cvIsNaN(q))
                    worst = HUGE_VAL;
                else if (!cvIsNaN(p) && p != q)
                    worst = std::max(worst, std::abs(p - q));
            }
        }
    EXPECT_GE(agree, 0.995 * src.total());
    const double tol = CV_MAT_DEPTH(src.type()) == CV_32F ? 1e-5 * (mx - mn) : 1.0;   // integers: one step
    EXPECT_LE(worst, tol);
}

TEST(Trilateral_OpenCL, exact_matches_cpu)
{
    TRILATERAL_REQUIRE_OPENCL();
    expectAgrees(scene(Size(131, 97), 1, 1), 2.5, false);   // widths that are not multiples of 8
    expectAgrees(scene(Size(90, 70), 3, 2), 3.0, false);
    expectAgrees(scene(Size(64, 48), 2, 3), 1.5, false);
    expectAgrees(scene(Size(40, 30), 4, 4), 2.0, false);
    expectAgrees(scene(Size(6, 45), 1, 12), 2.0, false);    // every vector of a row partial
}

TEST(Trilateral_OpenCL, fast_matches_cpu)
{
    TRILATERAL_REQUIRE_OPENCL();
    expectAgrees(scene(Size(157, 101), 1, 5), 6.0, true);   // three rings of box cells
    expectAgrees(scene(Size(120, 90), 3, 6), 4.0, true);
    expectAgrees(scene(Size(5, 60), 2, 13), 3.0, true);
}

TEST(Trilateral_OpenCL, integer_depths_and_missing_samples)
{
    TRILATERAL_REQUIRE_OPENCL();
    Mat s8, s16;
    scene(Size(77, 51), 1, 7).convertTo(s8, CV_8U, 255);
    scene(Size(60, 44), 3, 8).convertTo(s16, CV_16U, 65535);
    expectAgrees(s8, 2.0, false);
    expectAgrees(s16, 2.0, true);
    Mat holes = scene(Size(70, 50), 3, 9);
    holes.at<Vec3f>(10, 10)[1] = std::numeric_limits<float>::quiet_NaN();
    holes.at<Vec3f>(49, 69) = Vec3f::all(std::numeric_limits<float>::infinity());
    expectAgrees(holes, 2.0, false);
    // The missing samples come back unchanged.
    UMat u = holes.getUMat(ACCESS_READ), out;
    trilateralFilter(u, out, 2.0);
    const Mat o = out.getMat(ACCESS_READ);
    EXPECT_TRUE(cvIsNaN(o.at<Vec3f>(10, 10)[1]));
    EXPECT_TRUE(cvIsInf(o.at<Vec3f>(49, 69)[0]));
}

TEST(Trilateral_OpenCL, free_function_in_place_and_fall_backs)
{
    TRILATERAL_REQUIRE_OPENCL();
    const Mat src = scene(Size(64, 40), 1, 10);
    Mat expected;
    trilateralFilter(src, expected, 2.0);
    UMat u;
    src.copyTo(u);
    trilateralFilter(u, u, 2.0);   // in place
    Mat got = u.getMat(ACCESS_READ).clone();
    EXPECT_LE(cv::norm(got, expected, NORM_INF), 1e-5);
    // What the OpenCL path does not take runs on the CPU: CV_64F, 1-D, tiled.
    Mat d64;
    src.convertTo(d64, CV_64F);
    UMat u64 = d64.getUMat(ACCESS_READ), o64;
    trilateralFilter(u64, o64, 2.0);
    Mat e64;
    trilateralFilter(d64, e64, 2.0);
    EXPECT_EQ(cv::norm(o64.getMat(ACCESS_READ), e64, NORM_INF), 0.0);
    UMat tiled;
    trilateralFilter(src.getUMat(ACCESS_READ), tiled, 2.0, 0.15, TRILATERAL_TUNING_NOISE_AWARE, false, 16);
    Mat t;
    trilateralFilter(src, t, 2.0, 0.15, TRILATERAL_TUNING_NOISE_AWARE, false, 16);
    EXPECT_EQ(cv::norm(tiled.getMat(ACCESS_READ), t, NORM_INF), 0.0);
}

}} // namespace
