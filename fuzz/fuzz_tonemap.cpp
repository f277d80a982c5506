// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// libFuzzer target: cv::trilateral::TonemapTrilateral::process on fuzzed HDR pixels (any float
// bit pattern: negative, NaN, +-Inf, denormal, huge) of 1 to 4 channels and fuzzed parameters.
// Bad arguments must give a cv::Exception; a valid call a CV_32FC3 image of the input's size
// with every value in [0, 1] (tonemap.hpp).

#include "fuzz_common.hpp"

#include <opencv2/trilateral.hpp>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    FuzzedDataProvider in(data, size);
    // Input limits: at most 4096 pixels.
    const int rows = in.ConsumeIntegralInRange<int>(1, 64), cols = in.ConsumeIntegralInRange<int>(1, 64);
    static const int types[] = {CV_32FC3, CV_32FC3, CV_32FC1, CV_32FC4, CV_32FC2, CV_64FC3, CV_8UC3};
    const int type = types[in.ConsumeIntegralInRange<int>(0, 6)];
    const float gamma = (float)fuzz::pickDouble(in, 0.5, 3.0);
    const float contrast = (float)fuzz::pickDouble(in, 0.5, 8.0);
    const float saturation = (float)fuzz::pickDouble(in, 0.0, 1.5);
    const float sigmaSpace = (float)fuzz::pickDouble(in, 0.0, 12.0);
    const float beta = (float)fuzz::pickDouble(in, 0.01, 1.0);
    const float sigmaRange = (float)fuzz::pickDouble(in, 0.05, 2.0);
    const int baseFilter = fuzz::pickInt(in, 0, 1);
    const int reduction = fuzz::pickInt(in, 0, 8);
    const bool useSetters = in.ConsumeBool();
    // Pixels: raw bytes, or a scene-like range of magnitudes from them.
    const bool raw = in.ConsumeBool();
    if (fuzz::verbose())
        std::fprintf(stderr, "%dx%d type %d gamma %g contrast %g saturation %g sigmaSpace %g beta %g sigmaRange %g "
                     "base %d reduction %d setters %d raw %d\n", cols, rows, type, gamma, contrast, saturation, sigmaSpace,
                     beta, sigmaRange, baseFilter, reduction, (int)useSetters, (int)raw);
    cv::Mat hdr(rows, cols, type);
    fuzz::fillBytes(in, hdr);
    if (!raw && hdr.depth() == CV_32F)
    {
        float* p = hdr.ptr<float>();
        for (size_t i = 0; i < hdr.total() * hdr.channels(); i++)
        {
            uint32_t u;
            std::memcpy(&u, &p[i], 4);
            p[i] = std::ldexp((float)(u & 0xffff) / 65536.f, (int)((u >> 16) & 0x1f) - 16);   // 2^-16 .. 2^15
        }
    }

    try
    {
        cv::Ptr<cv::trilateral::TonemapTrilateral> t;
        if (useSetters)
        {
            t = cv::trilateral::createTonemapTrilateral();
            t->setGamma(gamma);
            t->setContrast(contrast);
            t->setSaturation(saturation);
            t->setSigmaSpace(sigmaSpace);
            t->setBeta(beta);
            t->setSigmaRange(sigmaRange);
            t->setBaseFilter(baseFilter);
            t->setReductionFactor(reduction);
        }
        else
            t = cv::trilateral::createTonemapTrilateral(gamma, contrast, saturation, sigmaSpace, beta);
        cv::Mat ldr;
        t->process(hdr, ldr);
        FUZZ_EXPECT(ldr.type() == CV_32FC3 && ldr.size() == hdr.size());
        FUZZ_EXPECT(fuzz::finiteAndBounded(ldr, 1.0));
        double lo;
        cv::minMaxIdx(ldr.reshape(1, 1), &lo, nullptr);
        FUZZ_EXPECT(lo >= 0.0);
    }
    catch (const cv::Exception&)
    {
    }
    return 0;
}
