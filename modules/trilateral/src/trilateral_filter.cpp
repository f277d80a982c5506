// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The trilateral filter: the stages chained on planar buffers, the public function and the
// Algorithm.

#include "precomp.hpp"
#include "stages_impl.hpp"
#include "window.hpp"
#include "algorithm_io.hpp"

namespace cv {
namespace trilateral {
namespace impl {

//! The filter's cost ceiling (trilateral_filter.hpp, "Limits"): each stage evaluates at most the
//! window's bounding box of taps for every sample.
const double kMaxTapEvaluations = 274877906944.0;   // 2^38

void checkWork(const Layout& L, int windowRadius, double sigmaSpace)
{
    double box = 1;
    for (int a = 0; a < L.ndims; a++)
        box *= 2.0 * std::min(windowRadius, L.size[a] - 1) + 1;
    if (box * (double)L.total > kMaxTapEvaluations)
        CV_Error_(Error::StsOutOfRange,
                  ("sigmaSpace = %g is too large for this signal: a window of radius %d (%.3g taps in its "
                   "bounding box) at each of %zu samples exceeds the limit of 2^38 tap evaluations",
                   sigmaSpace, windowRadius, box, L.total));
}

namespace {

struct Maps
{
    Mat gradient;   //!< G_theta, interleaved, signal shape
    Mat radius;     //!< CV_32SC1, signal shape
};

void checkOverrides(const TrilateralParams& o)
{
    auto ok = [](double v) { return isFinite(v) && v >= 0; };
    CV_Check(o.sigmaGradient, ok(o.sigmaGradient), "sigmaGradient override must be finite and >= 0 (0: derive)");
    CV_Check(o.regionThreshold, ok(o.regionThreshold), "regionThreshold override must be finite and >= 0 (0: derive)");
    CV_Check(o.sigmaRange, ok(o.sigmaRange), "sigmaRange override must be finite and >= 0 (0: derive)");
    CV_CheckGE(o.maxRegionLevel, -1, "maxRegionLevel override must be >= -1 (-1: derive)");
}

// The input as a planar field; a continuous one-channel signal of the working depth without
// missing samples is used in place.
template<typename WT>
void loadSignal(const Mat& src, Field<WT>& I, Field<WT>& valid)
{
    if (src.channels() == 1 && src.depth() == DataType<WT>::depth && checkRange(src, true))
    {
        I.wrap(const_cast<WT*>(src.ptr<WT>()), 1, src.total());
        valid.release();
        return;
    }
    toPlanar(src, I, valid);
}

template<typename WT>
TrilateralParams statsAndParams(const Layout& L, const Field<WT>& I, const Field<WT>& valid, const Field<WT>& grad,
                                double sigmaSpace, double beta, int tuning, const TrilateralParams& overrides)
{
    const int r = windowRadiusFor(L, sigmaSpace);
    checkWork(L, r, sigmaSpace);
    const double spread = gradientSpreadField(L, grad, I.components, valid, sigmaSpace);
    const double noise = tuning == TRILATERAL_TUNING_NOISE_AWARE ? estimateNoiseField(L, I, valid) : 0.0;
    return deriveParamsFromStats(L.ndims, sigmaSpace, beta, tuning, spread, noise, r, overrides);
}

template<typename WT>
TrilateralParams run(const Mat& src, Mat& dst, double sigmaSpace, double beta, int tuning,
                     const TrilateralParams& overrides, Maps* maps)
{
    const Layout L = Layout::of(src);
    Field<WT> I, valid;
    loadSignal(src, I, valid);
    Field<WT> out;
    TrilateralParams P;
    Field<WT> G, radius;
    if (L.ndims == 0)
    {
        // A single sample is its own result.
        P = deriveParamsFromStats(0, sigmaSpace, beta, tuning, 0.0, 0.0, 0, overrides);
        out = I;
        radius.create(1, 1);
        radius.data[0] = valid.empty() ? 0 : -1;
    }
    else
    {
        {
            Field<WT> grad;
            forwardGradientField(L, I, valid, grad);
            P = statsAndParams(L, I, valid, grad, sigmaSpace, beta, tuning, overrides);
            smoothGradientField(L, grad, I.components, valid, P.sigmaSpace, P.sigmaGradient, P.windowRadius, G);
        }
        findRegionsField(L, G, valid, P.regionThreshold, P.windowRadius, P.maxRegionLevel, radius);
        filterDetailField(L, I, G, radius, valid, P.sigmaSpace, P.sigmaRange, P.windowRadius, out);
    }
    if (maps)
    {
        if (L.ndims == 0)
            maps->gradient.release();
        else
            planarToMat(G, src, maps->gradient);
        maps->radius.create(src.dims, src.size.p, CV_32SC1);
        int* p = maps->radius.ptr<int>();
        for (size_t i = 0; i < radius.total; i++)
            p[i] = (int)radius.data[i];
    }
    // Every read of src is done: dst may be src.
    fromPlanar(out, valid, src, dst);
    return P;
}

//! The input as a continuous Mat, after every argument check the filter needs.
Mat checkedSignal(InputArray srcArr, double sigmaSpace, double beta, int tuning, const TrilateralParams& overrides)
{
    Mat src = srcArr.getMat();
    checkSignal(src, "src");
    checkSigmaSpace(sigmaSpace);
    checkBeta(beta);
    checkTuning(tuning);
    checkOverrides(overrides);
    return src.isContinuous() ? src : src.clone();
}

TrilateralParams filterImpl(InputArray srcArr, OutputArray dstArr, double sigmaSpace, double beta, int tuning,
                            const TrilateralParams& overrides, Maps* maps)
{
    const Mat src = checkedSignal(srcArr, sigmaSpace, beta, tuning, overrides);
    // An output that shares memory with the input is written after the last read of the input,
    // but dst.create() may reallocate: keep the input alive through a header copy.
    dstArr.create(src.dims, src.size.p, src.type());
    Mat dst = dstArr.getMat();
    Mat target = dst.isContinuous() ? dst : Mat(src.dims, src.size.p, src.type());
    TrilateralParams P = src.depth() == CV_64F
        ? run<double>(src, target, sigmaSpace, beta, tuning, overrides, maps)
        : run<float>(src, target, sigmaSpace, beta, tuning, overrides, maps);
    if (target.data != dst.data)
        target.copyTo(dst);
    return P;
}

} // namespace
} // namespace impl

void trilateralFilter(InputArray src, OutputArray dst, double sigmaSpace, double beta, int tuning)
{
    impl::filterImpl(src, dst, sigmaSpace, beta, tuning, TrilateralParams(), nullptr);
}

namespace stages {

TrilateralParams deriveParams(InputArray srcArr, double sigmaSpace, double beta, int tuning,
                              const TrilateralParams& overrides)
{
    using namespace impl;
    const Mat src = checkedSignal(srcArr, sigmaSpace, beta, tuning, overrides);
    const Layout L = Layout::of(src);
    if (L.ndims == 0)
        return deriveParamsFromStats(0, sigmaSpace, beta, tuning, 0.0, 0.0, 0, overrides);
    auto derive = [&](auto tag) {
        using WT = decltype(tag);
        Field<WT> I, valid, grad;
        loadSignal(src, I, valid);
        forwardGradientField(L, I, valid, grad);
        return statsAndParams(L, I, valid, grad, sigmaSpace, beta, tuning, overrides);
    };
    return src.depth() == CV_64F ? derive(double()) : derive(float());
}

} // namespace stages

namespace {

class TrilateralFilterImpl CV_FINAL : public TrilateralFilter
{
public:
    TrilateralFilterImpl(double sigmaSpace, double beta, int tuning)
    {
        setSigmaSpace(sigmaSpace);
        setBeta(beta);
        setTuning(tuning);
    }

    void filter(InputArray src, OutputArray dst) CV_OVERRIDE
    {
        impl::Maps maps;
        used_ = impl::filterImpl(src, dst, sigmaSpace_, beta_, tuning_, overrides_, &maps);
        gradient_ = maps.gradient;
        radius_ = maps.radius;
    }

    double getSigmaSpace() const CV_OVERRIDE { return sigmaSpace_; }
    void setSigmaSpace(double v) CV_OVERRIDE { impl::checkSigmaSpace(v); sigmaSpace_ = v; }
    double getBeta() const CV_OVERRIDE { return beta_; }
    void setBeta(double v) CV_OVERRIDE { impl::checkBeta(v); beta_ = v; }
    int getTuning() const CV_OVERRIDE { return tuning_; }
    void setTuning(int v) CV_OVERRIDE { impl::checkTuning(v); tuning_ = v; }

    double getSigmaGradient() const CV_OVERRIDE { return overrides_.sigmaGradient; }
    void setSigmaGradient(double v) CV_OVERRIDE { checkOverride(v, "sigmaGradient"); overrides_.sigmaGradient = v; }
    double getRegionThreshold() const CV_OVERRIDE { return overrides_.regionThreshold; }
    void setRegionThreshold(double v) CV_OVERRIDE { checkOverride(v, "regionThreshold"); overrides_.regionThreshold = v; }
    double getSigmaRange() const CV_OVERRIDE { return overrides_.sigmaRange; }
    void setSigmaRange(double v) CV_OVERRIDE { checkOverride(v, "sigmaRange"); overrides_.sigmaRange = v; }
    int getMaxRegionLevel() const CV_OVERRIDE { return overrides_.maxRegionLevel; }
    void setMaxRegionLevel(int v) CV_OVERRIDE
    {
        CV_CheckGE(v, -1, "maxRegionLevel must be >= -1 (-1: derive)");
        overrides_.maxRegionLevel = v;
    }

    TrilateralParams getUsedParams() const CV_OVERRIDE { return used_; }
    void getSmoothedGradient(OutputArray g) const CV_OVERRIDE { copyOrRelease(gradient_, g); }
    void getRegionRadius(OutputArray r) const CV_OVERRIDE { copyOrRelease(radius_, r); }

    void write(FileStorage& fs) const CV_OVERRIDE
    {
        writeFormat(fs);
        fs << "name" << getDefaultName()
           << "sigmaSpace" << sigmaSpace_
           << "beta" << beta_
           << "tuning" << tuning_
           << "sigmaGradient" << overrides_.sigmaGradient
           << "regionThreshold" << overrides_.regionThreshold
           << "sigmaRange" << overrides_.sigmaRange
           << "maxRegionLevel" << overrides_.maxRegionLevel;
    }

    void read(const FileNode& fn) CV_OVERRIDE
    {
        impl::checkAlgorithmName(fn, getDefaultName());
        impl::readParam(fn, "sigmaSpace", this, &TrilateralFilter::setSigmaSpace);
        impl::readParam(fn, "beta", this, &TrilateralFilter::setBeta);
        impl::readParam(fn, "tuning", this, &TrilateralFilter::setTuning);
        impl::readParam(fn, "sigmaGradient", this, &TrilateralFilter::setSigmaGradient);
        impl::readParam(fn, "regionThreshold", this, &TrilateralFilter::setRegionThreshold);
        impl::readParam(fn, "sigmaRange", this, &TrilateralFilter::setSigmaRange);
        impl::readParam(fn, "maxRegionLevel", this, &TrilateralFilter::setMaxRegionLevel);
    }

    // A valid FileStorage key, so that Algorithm::save() works (it writes the object under this name).
    String getDefaultName() const CV_OVERRIDE { return "opencv_trilateral_TrilateralFilter"; }

private:
    static void checkOverride(double v, const char* name)
    {
        if (!(impl::isFinite(v) && v >= 0))
            CV_Error_(Error::StsOutOfRange, ("%s must be finite and >= 0 (0: derive), got %g", name, v));
    }
    static void copyOrRelease(const Mat& m, OutputArray out)
    {
        if (m.empty())
            out.release();
        else
            m.copyTo(out);
    }

    double sigmaSpace_ = 4.0, beta_ = 0.15;
    int tuning_ = TRILATERAL_TUNING_NOISE_AWARE;
    TrilateralParams overrides_;
    TrilateralParams used_;
    Mat gradient_, radius_;
};

} // namespace

Ptr<TrilateralFilter> TrilateralFilter::create() { return createTrilateralFilter(); }

Ptr<TrilateralFilter> createTrilateralFilter(double sigmaSpace, double beta, int tuning)
{
    return makePtr<TrilateralFilterImpl>(sigmaSpace, beta, tuning);
}

}} // namespace cv::trilateral
