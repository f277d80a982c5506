// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The module against the brute-force transcription of the equations in test_reference.hpp:
// stage by stage and end to end, on small seeded random signals (white noise, and smooth ones) of
// every supported depth, channel count and dimensionality, for several sigmas.

#include "test_precomp.hpp"
#include "test_reference.hpp"

namespace opencv_test { namespace {

Mat randomSignal(const std::vector<int>& sizes, int type, uint64 seed)
{
    Mat m((int)sizes.size(), sizes.data(), type);
    RNG rng(seed);
    const int depth = CV_MAT_DEPTH(type);
    if (depth == CV_8U)
        rng.fill(m, RNG::UNIFORM, 0, 256);
    else if (depth == CV_16U)
        rng.fill(m, RNG::UNIFORM, 0, 65536);
    else
        rng.fill(m, RNG::UNIFORM, -1.0, 1.0);
    return m;
}

/** A smooth signal with a little noise: waves along every axis, a phase per channel. Its
gradients change slowly, so the adaptive regions span most of the window and every tap of the
detail filter carries weight (on white noise they collapse to the centre sample). */
Mat smoothSignal(const std::vector<int>& sizes, int type, uint64 seed)
{
    Mat m((int)sizes.size(), sizes.data(), CV_MAKETYPE(CV_64F, CV_MAT_CN(type)));
    RNG rng(seed);
    const int D = (int)sizes.size(), C = m.channels();
    double* v = m.ptr<double>();
    for (size_t i = 0; i < m.total(); i++)
    {
        size_t rest = i;
        double wave[4] = {0, 0, 0, 0};
        for (int d = D - 1; d >= 0; d--)
        {
            const double x = (double)(rest % sizes[d]);
            rest /= sizes[d];
            for (int c = 0; c < C; c++)
                wave[c] += std::sin(0.2 * (d + 1) * x + c);
        }
        for (int c = 0; c < C; c++)
            v[i * C + c] = wave[c] / D + rng.uniform(-0.05, 0.05);   // in [-1.05, 1.05]
    }
    const int depth = CV_MAT_DEPTH(type);
    Mat out;
    if (depth == CV_8U)
        m.convertTo(out, type, 120, 128);
    else if (depth == CV_16U)
        m.convertTo(out, type, 30000, 32768);
    else
        m.convertTo(out, type);
    return out;
}

double signalRange(const Mat& m)
{
    CV_Assert(m.isContinuous());
    double mn, mx;
    minMaxLoc(Mat(1, (int)(m.total() * m.channels()), m.depth(), m.data), &mn, &mx);
    return std::max(mx - mn, 1e-12);
}

//! Largest absolute difference between a module result and a reference signal.
double maxDiff(const Mat& got, const ref::Signal& want)
{
    Mat g;
    got.convertTo(g, CV_64F);
    g = g.isContinuous() ? g : g.clone();
    double m = 0;
    for (size_t i = 0; i < want.v.size(); i++)
        m = std::max(m, std::abs(g.ptr<double>()[i] - want.v[i]));
    return m;
}

struct Case
{
    std::vector<int> sizes;
    int type;
    double sigma;
    bool smooth;   //!< smoothSignal instead of randomSignal
};

Mat caseSignal(const Case& c, uint64 seed)
{
    return c.smooth ? smoothSignal(c.sizes, c.type, seed) : randomSignal(c.sizes, c.type, seed);
}

std::string describe(const Case& c)
{
    std::string s = typeToString(c.type) + " ";
    for (size_t i = 0; i < c.sizes.size(); i++)
        s += (i ? "x" : "") + std::to_string(c.sizes[i]);
    return s + " sigma " + std::to_string(c.sigma) + (c.smooth ? " smooth" : "");
}

std::vector<Case> cases()
{
    std::vector<Case> out;
    // White noise, and smooth signals long enough along the innermost axis for the kernels'
    // register blocks (which need the window and a whole block inside a line) in 2-D and 3-D.
    const std::vector<std::pair<std::vector<int>, bool> > shapes = {
        {{1, 41}, false}, {{37, 1}, false}, {{11, 13}, false}, {{5, 6, 7}, false},
        {{6, 44}, true}, {{3, 4, 36}, true}};
    const int depths[] = {CV_8U, CV_16U, CV_32F, CV_64F};
    const double sigmas[] = {0.8, 1.5, 3.0};
    int i = 0;
    for (const auto& s : shapes)
        for (int d : depths)
            for (int cn = 1; cn <= 4; cn++)
            {
                // Every shape, depth and channel count; the sigmas rotate to keep the run short.
                out.push_back(Case{s.first, CV_MAKETYPE(d, cn), sigmas[i % 3], s.second});
                i++;
            }
    out.push_back(Case{{9, 10}, CV_32FC1, 5.0, false});   // window larger than the signal
    return out;
}

TEST(Trilateral_Reference, stages_match_transcription)
{
    for (const Case& c : cases())
    {
        SCOPED_TRACE(describe(c));
        const Mat src = caseSignal(c, 1234 + c.type);
        const ref::Signal s = ref::fromMat(src);
        const double range = signalRange(src);
        const int C = src.channels(), D = s.D(), K = C * D;

        // Gradient: exact up to the rounding of the working precision.
        Mat grad;
        stages::forwardGradient(src, grad);
        const std::vector<double> g = ref::gradient(s);
        ref::Signal gs; gs.size = s.size; gs.C = K; gs.v = g;
        EXPECT_LE(maxDiff(grad, gs), 1e-6 * range);

        // Derived parameters (paper rules).
        const TrilateralParams P = stages::deriveParams(src, c.sigma, 0.15, TRILATERAL_TUNING_PAPER);
        const double spread = ref::spread(s, g, c.sigma);
        EXPECT_NEAR(P.gradientSpread, spread, 1e-5 * std::max(spread, range));
        EXPECT_NEAR(P.sigmaGradient, 0.15 * spread, 1e-5 * std::max(spread, range));
        EXPECT_EQ(P.regionThreshold, P.sigmaGradient);
        EXPECT_EQ(P.sigmaRange, P.sigmaGradient);

        // Gradient smoothing, on the module's gradient with the module's parameters.
        Mat G;
        stages::smoothGradient(grad, G, C, c.sigma, P.sigmaGradient, P.windowRadius);
        const std::vector<double> gref = ref::smoothGradient(s, g, c.sigma, P.sigmaGradient, P.windowRadius);
        ref::Signal Gs; Gs.size = s.size; Gs.C = K; Gs.v = gref;
        EXPECT_LE(maxDiff(G, Gs), 2e-5 * range);

        // Regions: discrete, so compare on the module's own G_theta.
        Mat radius;
        stages::findRegions(G, P.regionThreshold, P.windowRadius, P.maxRegionLevel, radius);
        Mat G64;
        G.convertTo(G64, CV_64F);
        const std::vector<double> gm(G64.ptr<double>(), G64.ptr<double>() + G64.total() * K);
        const std::vector<int> rref = ref::regions(s, gm, K, P.regionThreshold, P.windowRadius, P.maxRegionLevel);
        int mismatches = 0;
        for (size_t i = 0; i < rref.size(); i++)
            mismatches += radius.ptr<int>()[i] != rref[i];
        EXPECT_EQ(mismatches, 0);

        // Detail filter on the module's G_theta and regions.
        Mat src64, out;
        src.convertTo(src64, G.depth());
        stages::filterDetail(src64, G, radius, out, c.sigma, P.sigmaRange, P.windowRadius);
        std::vector<int> rm(radius.ptr<int>(), radius.ptr<int>() + radius.total());
        const ref::Signal dref = ref::detail(s, gm, rm, c.sigma, P.sigmaRange, P.windowRadius);
        EXPECT_LE(maxDiff(out, dref), 2e-5 * range);
    }
}

TEST(Trilateral_Reference, filter_matches_transcription)
{
    int checked = 0;
    for (const Case& c : cases())
    {
        SCOPED_TRACE(describe(c));
        const Mat src = caseSignal(c, 99 + c.type);
        const ref::Result want = ref::trilateral(ref::fromMat(src), c.sigma, 0.15);
        Mat dst;
        trilateralFilter(src, dst, c.sigma, 0.15, TRILATERAL_TUNING_PAPER);
        ASSERT_EQ(dst.type(), src.type());
        ASSERT_EQ(dst.dims, src.dims);
        const int depth = src.depth();
        // Integer results are rounded: one level. Float: working-precision rounding and the
        // polynomial exp(). Double: exact up to rounding.
        const double tol = depth == CV_8U || depth == CV_16U ? 1.0
                         : depth == CV_32F ? 1e-4 * signalRange(src) : 1e-9 * signalRange(src);
        ref::Signal expected = want.out;
        if (depth == CV_8U || depth == CV_16U)
            expected = ref::fromMat(ref::toMat(want.out, src));
        EXPECT_LE(maxDiff(dst, expected), tol);
        checked++;
    }
    EXPECT_EQ(checked, (int)cases().size());
}

}} // namespace
