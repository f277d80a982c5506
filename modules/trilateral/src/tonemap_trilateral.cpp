// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// TonemapTrilateral: clean-up of the input and its luminance, base/detail compression, exposure,
// colour and gamma. The base layers are in tonemap_base.cpp.

#include "precomp.hpp"
#include "opencv2/trilateral/tonemap.hpp"
#include "tonemap_base.hpp"
#include "algorithm_io.hpp"

#include "opencv2/core/hal/hal.hpp"

namespace cv {
namespace trilateral {

namespace {

// Rec. 709 luminance of linear BGR.
constexpr float kLumB = 0.0722f, kLumG = 0.7152f, kLumR = 0.2126f;
// Luminance below this fraction of the median is raised to it before the logarithm.
constexpr float kLumFloor = 1e-8f;
// The base's contrast is measured between these percentiles (fractions).
constexpr double kBaseLow = 0.01, kBaseHigh = 0.99;
// Exposure: the median pixel is mid grey, unless more than kBrightFraction of the pixels would then
// be brighter than white; above kShoulder the display luminance rolls off smoothly towards 1.
constexpr double kMidGrey = 0.18, kBrightFraction = 0.03;
constexpr float kShoulder = 0.6f;
// Percentiles are taken over at most about this many pixels.
constexpr size_t kPercentileSamples = 1 << 20;

bool finite(double v) { return cvIsNaN(v) == 0 && cvIsInf(v) == 0; }

//! Value at fraction p of the sorted data (nearest rank); reorders `v`.
float percentile(std::vector<float>& v, double p)
{
    const size_t k = (size_t)std::llround(p * (double)(v.size() - 1));
    std::nth_element(v.begin(), v.begin() + (ptrdiff_t)k, v.end());
    return v[k];
}

//! A channel value as the tone mapper reads it: negative values and NaN are 0, +Inf is `posInf`.
inline float cleanValue(float a, float posInf)
{
    return a > 0.f ? (a <= FLT_MAX ? a : posInf) : 0.f;   // NaN fails both comparisons
}

//! The largest finite value of the image (0 if there is none), which stands in for +Inf.
float largestFinite(const Mat& src)
{
    const int n = src.cols * src.channels();
    Mutex lock;
    float m = 0.f;
    parallel_for_(Range(0, src.rows), [&](const Range& rows) {
        float local = 0.f;
        for (int y = rows.start; y < rows.end; y++)
        {
            const float* s = src.ptr<float>(y);
            for (int i = 0; i < n; i++)
                if (s[i] > local && s[i] <= FLT_MAX)
                    local = s[i];
        }
        AutoLock guard(lock);
        m = std::max(m, local);
    });
    return m;
}

//! Luminance of the cleaned input (its only channel, or Rec. 709 of B, G, R).
void luminance(const Mat& src, float posInf, Mat& lum)
{
    const int cn = src.channels();
    lum.create(src.size(), CV_32FC1);
    parallel_for_(Range(0, src.rows), [&](const Range& rows) {
        for (int y = rows.start; y < rows.end; y++)
        {
            const float* s = src.ptr<float>(y);
            float* Y = lum.ptr<float>(y);
            for (int x = 0; x < src.cols; x++, s += cn)
                Y[x] = cn == 1 ? cleanValue(s[0], posInf)
                               : kLumB * cleanValue(s[0], posInf) + kLumG * cleanValue(s[1], posInf) +
                                 kLumR * cleanValue(s[2], posInf);
        }
    });
}

class TonemapTrilateralImpl CV_FINAL : public TonemapTrilateral
{
public:
    TonemapTrilateralImpl(float gamma, float contrast, float saturation, float sigmaSpace, float beta)
    {
        setGamma(gamma);
        setContrast(contrast);
        setSaturation(saturation);
        setSigmaSpace(sigmaSpace);
        setBeta(beta);
    }

    void process(InputArray srcArr, OutputArray dstArr) CV_OVERRIDE
    {
        Mat src = srcArr.getMat();
        if (src.empty())
            CV_Error(Error::StsBadArg, "src must not be empty");
        CV_CheckEQ(src.dims, 2, "src must be a 2-D image");
        CV_CheckDepthEQ(src.depth(), CV_32F, "src must be CV_32F linear radiance");
        CV_Check(src.channels(), src.channels() == 1 || src.channels() == 3 || src.channels() == 4,
                 "src must have 1 (luminance), 3 (BGR) or 4 (BGRA) channels");
        stageNames_.clear();
        stageMs_.clear();
        usedReduction_ = 0;
        usedSigma_ = sigmaSpace_ > 0 ? sigmaSpace_ : std::max(1.f, 0.02f * (float)std::max(src.cols, src.rows));

        int64 t0 = getTickCount();
        const float posInf = largestFinite(src);
        Mat lum;
        luminance(src, posInf, lum);
        std::vector<float> values;
        collect(lum, lum, values);
        if (values.empty())
        {
            // Nothing is lit: black, with a base of zeros.
            dstArr.create(src.size(), CV_32FC3);
            dstArr.setTo(Scalar::all(0));
            base_.create(src.size(), CV_32FC1);
            base_.setTo(Scalar::all(0));
            addStage("luminance", t0);
            return;
        }
        // Relative to the median, the log luminance is the same for any scale of the input.
        const float median = percentile(values, 0.5);
        Mat logLum(src.size(), CV_32FC1);
        const float invMedian = 1.f / median, toLog10 = (float)(1.0 / std::log(10.0));
        parallel_for_(Range(0, src.rows), [&](const Range& rows) {
            for (int y = rows.start; y < rows.end; y++)
            {
                const float* Y = lum.ptr<float>(y);
                float* l = logLum.ptr<float>(y);
                for (int x = 0; x < src.cols; x++)
                    l[x] = std::max(Y[x] * invMedian, kLumFloor);
                hal::log32f(l, l, src.cols);
                for (int x = 0; x < src.cols; x++)
                    l[x] *= toLog10;
            }
        });
        addStage("luminance", t0);

        t0 = getTickCount();
        if (baseFilter_ == TONEMAP_BASE_BILATERAL)
        {
            impl::bilateralBase(logLum, base_, usedSigma_, sigmaRange_);
            addStage("base: bilateral filter (full resolution)", t0);
        }
        else
        {
            double reducedMs = 0, upsampleMs = 0;
            usedReduction_ = impl::trilateralBase(logLum, base_, usedSigma_, beta_, sigmaRange_, reduction_, reducedMs,
                                                  upsampleMs);
            const bool reduced = usedReduction_ > 1;
            stageNames_.push_back(reduced ? "base: trilateral filter (reduced resolution)"
                                          : "base: trilateral filter (full resolution)");
            stageMs_.push_back(reducedMs);
            if (reduced)
            {
                stageNames_.push_back("base: tilted-plane upsampling");
                stageMs_.push_back(upsampleMs);
            }
        }

        t0 = getTickCount();
        compress(lum, logLum, values);
        const float white = exposure(lum, logLum, values);
        values = std::vector<float>();
        colour(src, posInf, lum, logLum, white, dstArr);
        // Report the base in log10 units of the input.
        base_ += Scalar::all(std::log10((double)median));
        addStage("compression, colour, gamma", t0);
    }

    float getGamma() const CV_OVERRIDE { return gamma_; }
    void setGamma(float v) CV_OVERRIDE
    {
        CV_Check(v, finite(v) && v > 0, "gamma must be finite and > 0");
        gamma_ = v;
    }
    float getContrast() const CV_OVERRIDE { return contrast_; }
    void setContrast(float v) CV_OVERRIDE
    {
        CV_Check(v, finite(v) && v > 0, "contrast must be finite and > 0 (natural log of a ratio)");
        contrast_ = v;
    }
    float getSaturation() const CV_OVERRIDE { return saturation_; }
    void setSaturation(float v) CV_OVERRIDE
    {
        CV_Check(v, finite(v) && v >= 0, "saturation must be finite and >= 0");
        saturation_ = v;
    }
    float getSigmaSpace() const CV_OVERRIDE { return sigmaSpace_; }
    void setSigmaSpace(float v) CV_OVERRIDE
    {
        CV_Check(v, finite(v) && v >= 0, "sigmaSpace must be finite and >= 0 (0: 2% of the image size)");
        sigmaSpace_ = v;
    }
    float getBeta() const CV_OVERRIDE { return beta_; }
    void setBeta(float v) CV_OVERRIDE
    {
        CV_Check(v, finite(v) && v > 0 && v <= 1, "beta must be in (0, 1]");
        beta_ = v;
    }
    float getSigmaRange() const CV_OVERRIDE { return sigmaRange_; }
    void setSigmaRange(float v) CV_OVERRIDE
    {
        CV_Check(v, finite(v) && v > 0, "sigmaRange must be finite and > 0 (log10 units)");
        sigmaRange_ = v;
    }
    int getReductionFactor() const CV_OVERRIDE { return reduction_; }
    void setReductionFactor(int v) CV_OVERRIDE
    {
        CV_CheckGE(v, 0, "reductionFactor must be >= 0 (0: automatic, 1: full resolution)");
        reduction_ = v;
    }
    int getUsedReductionFactor() const CV_OVERRIDE { return usedReduction_; }
    int getBaseFilter() const CV_OVERRIDE { return baseFilter_; }
    void setBaseFilter(int v) CV_OVERRIDE
    {
        CV_Check(v, v == TONEMAP_BASE_TRILATERAL || v == TONEMAP_BASE_BILATERAL,
                 "baseFilter must be TONEMAP_BASE_TRILATERAL or TONEMAP_BASE_BILATERAL");
        baseFilter_ = v;
    }

    void getBaseLayer(OutputArray base) const CV_OVERRIDE
    {
        if (base_.empty())
            base.release();
        else
            base_.copyTo(base);
    }
    float getUsedSigmaSpace() const CV_OVERRIDE { return usedSigma_; }
    void getStageTimes(std::vector<String>& names, std::vector<double>& ms) const CV_OVERRIDE
    {
        names = stageNames_;
        ms = stageMs_;
    }

    void write(FileStorage& fs) const CV_OVERRIDE
    {
        writeFormat(fs);
        fs << "name" << getDefaultName()
           << "gamma" << gamma_
           << "contrast" << contrast_
           << "saturation" << saturation_
           << "sigmaSpace" << sigmaSpace_
           << "beta" << beta_
           << "sigmaRange" << sigmaRange_
           << "reductionFactor" << reduction_
           << "baseFilter" << baseFilter_;
    }

    void read(const FileNode& fn) CV_OVERRIDE
    {
        impl::checkAlgorithmName(fn, getDefaultName());
        impl::readParam(fn, "gamma", this, &TonemapTrilateral::setGamma);
        impl::readParam(fn, "contrast", this, &TonemapTrilateral::setContrast);
        impl::readParam(fn, "saturation", this, &TonemapTrilateral::setSaturation);
        impl::readParam(fn, "sigmaSpace", this, &TonemapTrilateral::setSigmaSpace);
        impl::readParam(fn, "beta", this, &TonemapTrilateral::setBeta);
        impl::readParam(fn, "sigmaRange", this, &TonemapTrilateral::setSigmaRange);
        impl::readParam(fn, "reductionFactor", this, &TonemapTrilateral::setReductionFactor);
        impl::readParam(fn, "baseFilter", this, &TonemapTrilateral::setBaseFilter);
    }

    // A valid FileStorage key, so that Algorithm::save() works (it writes the object under this name).
    String getDefaultName() const CV_OVERRIDE { return "opencv_trilateral_TonemapTrilateral"; }

private:
    void addStage(const char* name, int64 t0)
    {
        stageNames_.push_back(name);
        stageMs_.push_back(impl::msSince(t0));
    }

    /** The values of `m` at the pixels of positive luminance (the others are black whatever
    happens), for the percentiles: all of them up to kPercentileSamples pixels, else those of every
    n-th pixel in scan order. The choice depends on the image's size only, so the percentiles scale
    with the input like the data. */
    static void collect(const Mat& lum, const Mat& m, std::vector<float>& values)
    {
        values.clear();
        const size_t total = lum.total(), step = std::max<size_t>(1, total / kPercentileSamples);
        const size_t cols = (size_t)lum.cols;
        for (size_t i = 0; i < total; i += step)
        {
            const int y = (int)(i / cols), x = (int)(i % cols);
            if (lum.ptr<float>(y)[x] > 0.f)
                values.push_back(m.ptr<float>(y)[x]);
        }
    }

    //! logLum becomes k (B - B_hi) + (l - B): the base compressed to the target contrast, the detail kept.
    void compress(const Mat& lum, Mat& logLum, std::vector<float>& values) const
    {
        collect(lum, base_, values);
        const float lo = percentile(values, kBaseLow), hi = percentile(values, kBaseHigh);
        const double span = (double)hi - lo;
        const float k = span > 0 ? (float)std::min(1.0, contrast_ / (std::log(10.0) * span)) : 1.f;
        for (int y = 0; y < logLum.rows; y++)
        {
            const float* B = base_.ptr<float>(y);
            float* l = logLum.ptr<float>(y);
            for (int x = 0; x < logLum.cols; x++)
                l[x] = k * (B[x] - hi) + (l[x] - B[x]);
        }
    }

    //! The compressed log luminance that is displayed as white (before the shoulder).
    static float exposure(const Mat& lum, const Mat& logLum, std::vector<float>& values)
    {
        collect(lum, logLum, values);
        const float median = percentile(values, 0.5);
        const float bright = percentile(values, 1.0 - kBrightFraction);
        return std::max((float)(median - std::log10(kMidGrey)), bright);
    }

    //! C_out = min(1, shoulder((C/Y)^s 10^(l - white)))^(1/gamma), computed in the log domain.
    void colour(const Mat& src, float posInf, const Mat& lum, const Mat& logLum, float white, OutputArray dstArr) const
    {
        const int W = src.cols, cn = src.channels();
        dstArr.create(src.size(), CV_32FC3);
        Mat dst = dstArr.getMat();
        const float ln10 = (float)std::log(10.0), invGamma = 1.f / gamma_, s = saturation_;
        const float lnShoulder = std::log(kShoulder);
        const bool ratios = cn > 1 && s > 0;
        parallel_for_(Range(0, src.rows), [&](const Range& rows) {
            std::vector<float> t(3 * (size_t)W), c(3 * (size_t)W);
            for (int y = rows.start; y < rows.end; y++)
            {
                const float* in = src.ptr<float>(y);
                const float* Y = lum.ptr<float>(y);
                const float* l = logLum.ptr<float>(y);
                float* d = dst.ptr<float>(y);
                if (ratios)
                {
                    for (int x = 0; x < W; x++)
                        for (int k = 0; k < 3; k++)
                        {
                            c[3 * x + k] = cleanValue(in[x * cn + k], posInf);
                            t[3 * x + k] = c[3 * x + k] > 0.f ? c[3 * x + k] / Y[x] : 1.f;
                        }
                    hal::log32f(t.data(), t.data(), 3 * W);
                }
                for (int x = 0; x < W; x++)
                {
                    float L = ln10 * (l[x] - white);
                    if (L > lnShoulder)
                    {
                        // Above the shoulder: 1 - (1 - shoulder) exp(-(y - shoulder) / (1 - shoulder)),
                        // which continues the identity with slope 1 and tends to 1.
                        const float yv = std::exp(std::min(L, 20.f));
                        L = std::log(1.f - (1.f - kShoulder) * std::exp(-(yv - kShoulder) / (1.f - kShoulder)));
                    }
                    for (int k = 0; k < 3; k++)
                    {
                        float& v = t[3 * x + k];
                        v = std::min(0.f, (ratios ? s * v : 0.f) + L) * invGamma;
                    }
                }
                hal::exp32f(t.data(), d, 3 * W);
                for (int x = 0; x < W; x++)
                    for (int k = 0; k < 3; k++)
                        if (Y[x] <= 0.f || (ratios && c[3 * x + k] <= 0.f))
                            d[3 * x + k] = 0.f;
            }
        });
    }

    float gamma_ = 2.2f, contrast_ = 4.f, saturation_ = 0.7f, sigmaSpace_ = 0.f, beta_ = 0.15f, sigmaRange_ = 0.4f;
    int baseFilter_ = TONEMAP_BASE_TRILATERAL;
    int reduction_ = 0, usedReduction_ = 0;
    Mat base_;
    float usedSigma_ = 0.f;
    std::vector<String> stageNames_;
    std::vector<double> stageMs_;
};

} // namespace

Ptr<TonemapTrilateral> TonemapTrilateral::create() { return createTonemapTrilateral(); }

Ptr<TonemapTrilateral> createTonemapTrilateral(float gamma, float contrast, float saturation, float sigmaSpace,
                                               float beta)
{
    return makePtr<TonemapTrilateralImpl>(gamma, contrast, saturation, sigmaSpace, beta);
}

}} // namespace cv::trilateral
