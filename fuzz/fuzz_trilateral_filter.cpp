// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// libFuzzer target: cv::trilateral::trilateralFilter / TrilateralFilter and the stages on a
// fuzzed signal (dimensions, shape, depth, channels, sample bytes with NaN/Inf) and fuzzed
// parameters (sigma, beta, tuning, overrides). Bad arguments must give a cv::Exception; a valid
// call must give a result of the input's shape and type, maps of the documented shape, and
// finite output samples where the input is finite and moderate.

#include "fuzz_common.hpp"

#include <opencv2/trilateral.hpp>
#include "../modules/trilateral/src/stages.hpp"   // the stages: internal, exported for tests and fuzzers

namespace tri = cv::trilateral;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    FuzzedDataProvider in(data, size);
    // Input limits: at most 1500 samples (one line may cross a work chunk of 1024), 1-4 axes.
    const int dims = in.ConsumeIntegralInRange<int>(1, 4);
    std::vector<int> shape;
    size_t total = 1;
    for (int a = 0; a < dims; a++)
    {
        shape.push_back(in.ConsumeIntegralInRange<int>(1, a == dims - 1 ? 1500 : 24));
        total *= (size_t)shape.back();
    }
    if (total > 1500)
        return 0;
    static const int depths[] = {CV_8U, CV_16U, CV_32F, CV_64F, CV_8U, CV_32F, CV_64F, CV_16S, CV_32S, CV_16F};
    const int depth = depths[in.ConsumeIntegralInRange<int>(0, 9)];
    const int channels = in.ConsumeIntegralInRange<int>(1, 5);
    const double sigma = fuzz::pickDouble(in, 0.3, 6.0);
    const double beta = fuzz::pickDouble(in, 0.01, 1.0);
    const int tuning = fuzz::pickInt(in, 0, 1);
    double overrides[3];
    for (double& o : overrides)
        o = in.ConsumeBool() ? 0.0 : fuzz::pickDouble(in, 0.0, 2.0);
    const int maxLevel = in.ConsumeBool() ? -1 : fuzz::pickInt(in, -1, 8);
    const int stageRadius = fuzz::pickInt(in, 0, 20), stageLevel = fuzz::pickInt(in, 0, 6);
    const bool useAlgorithm = in.ConsumeBool();

    // Work limit: a valid sigma (or stage radius) whose window, its bounding box clipped to the
    // signal, times the samples exceeds 2e6 taps per stage is skipped. The filter's own ceiling
    // (2^38) is far above what 1500 samples can reach, and under the sanitizers the generic N-D
    // loops take seconds for 1e7 taps: 3-D and 4-D signals with wide windows would dominate a run.
    auto taps = [&](double radius) {
        double box = 1;
        for (int a = 0; a < dims; a++)
            box *= 2.0 * std::min(radius, (double)(shape[a] - 1)) + 1;
        return box * (double)total;
    };
    if ((std::isfinite(sigma) && sigma > 0 && taps(std::ceil(3 * sigma)) > 2e6) || taps(std::max(stageRadius, 0)) > 2e6)
        return 0;
    cv::Mat src(dims, shape.data(), CV_MAKETYPE(depth, channels));
    fuzz::fillBytes(in, src);
    const bool moderate = depth == CV_8U || depth == CV_16U || fuzz::finiteAndBounded(src, 1e6);
    if (fuzz::verbose())
        std::fprintf(stderr, "dims %d total %zu depth %d channels %d sigma %g beta %g tuning %d overrides %g %g %g "
                     "maxLevel %d stage radius %d level %d algorithm %d\n", dims, total, depth, channels, sigma, beta,
                     tuning, overrides[0], overrides[1], overrides[2], maxLevel, stageRadius, stageLevel, (int)useAlgorithm);

    cv::Mat dst;
    try
    {
        if (useAlgorithm)
        {
            cv::Ptr<tri::TrilateralFilter> f = tri::createTrilateralFilter(sigma, beta, tuning);
            f->setSigmaGradient(overrides[0]);
            f->setRegionThreshold(overrides[1]);
            f->setSigmaRange(overrides[2]);
            f->setMaxRegionLevel(maxLevel);
            f->filter(src, dst);
            const tri::TrilateralParams p = f->getUsedParams();
            cv::Mat g, r;
            f->getSmoothedGradient(g);
            f->getRegionRadius(r);
            FUZZ_EXPECT(r.type() == CV_32SC1 && r.total() == src.total());
            double lo, hi;
            cv::minMaxIdx(cv::Mat(1, (int)r.total(), CV_32S, r.data), &lo, &hi);
            FUZZ_EXPECT(lo >= -1 && hi <= std::max(p.windowRadius, 0));
            FUZZ_EXPECT(g.empty() || g.total() == src.total());
        }
        else
            tri::trilateralFilter(src, dst, sigma, beta, tuning);
        FUZZ_EXPECT(dst.type() == src.type() && dst.dims == src.dims && dst.total() == src.total());
        if (moderate && depth != CV_8U && depth != CV_16U)
            FUZZ_EXPECT(fuzz::finiteAndBounded(dst, 1e7));
    }
    catch (const cv::Exception&)
    {
    }

    // The stages with their own (absurd) window radius and level.
    try
    {
        cv::Mat grad, G, radius, mn, mx, out;
        tri::stages::forwardGradient(src, grad);
        tri::stages::estimateNoise(src);
        tri::stages::gradientSpread(grad, channels, sigma);
        tri::stages::minMaxStackLevel(grad, stageLevel, stageRadius, mn, mx);
        tri::stages::smoothGradient(grad, G, channels, sigma, overrides[0], stageRadius);
        tri::stages::findRegions(G, overrides[1], stageRadius, stageLevel, radius);
        cv::Mat work;
        src.convertTo(work, G.depth());
        tri::stages::filterDetail(work, G, radius, out, sigma, overrides[2], stageRadius);
        FUZZ_EXPECT(out.total() == src.total());
    }
    catch (const cv::Exception&)
    {
    }
    return 0;
}
