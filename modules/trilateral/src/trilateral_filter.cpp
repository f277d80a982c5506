// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The trilateral filter: the stages chained on planar buffers, the public function and the
// Algorithm.

#include "precomp.hpp"
#include "stages_impl.hpp"
#include "fast_filter.hpp"
#include "ocl_filter.hpp"
#include "window.hpp"
#include "algorithm_io.hpp"

#include "opencv2/core/ocl.hpp"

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

struct FilterOptions
{
    bool fast = false;
    int tileSize = 0;   //!< 0: no tiling
};

struct Maps
{
    Mat gradient;   //!< G_theta, interleaved, signal shape
    Mat radius;     //!< CV_32SC1, signal shape
    UMat ugradient, uradius;   //!< the same, after the OpenCL path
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

/** Stages 1-3 on the samples of one box (the whole signal, or a tile with its halo), with the
parameters derived for the whole signal. `grad` is consumed. */
template<typename WT>
void filterFields(const Layout& L, const Field<WT>& I, const Field<WT>& valid, Field<WT>& grad,
                  const TrilateralParams& P, bool fast, Field<WT>& G, Field<WT>& radius, Field<WT>& out)
{
    if (fast)
        smoothGradientFieldFast(L, grad, I.components, valid, P.sigmaSpace, P.sigmaGradient, P.windowRadius, G);
    else
        smoothGradientField(L, grad, I.components, valid, P.sigmaSpace, P.sigmaGradient, P.windowRadius, G);
    grad.release();
    findRegionsField(L, G, valid, P.regionThreshold, P.windowRadius, P.maxRegionLevel, radius);
    if (fast)
        filterDetailFieldFast(L, I, G, radius, valid, P.sigmaSpace, P.sigmaRange, P.windowRadius, out);
    else
        filterDetailField(L, I, G, radius, valid, P.sigmaSpace, P.sigmaRange, P.windowRadius, out);
}

/** The parameters of a signal too large to hold its intermediate fields: the statistics of §3.3
gathered tile by tile. G_avg needs the gradient magnitudes over a ball of radius sigmaSpace
around each core sample, and the gradient one sample more; the prefix sums along the innermost
axis are carried from tile to tile, so the spread and the noise samples are exactly those of
the whole signal. */
template<typename WT>
TrilateralParams tiledParams(const Mat& src, const Layout& L, int tile, double sigmaSpace, double beta, int tuning,
                             const TrilateralParams& overrides)
{
    const int D = L.ndims, C = src.channels();
    const int r = windowRadiusFor(L, sigmaSpace);
    checkWork(L, r, sigmaSpace);
    const int hs = (int)std::floor(sigmaSpace) + 1;
    const bool noiseAware = tuning == TRILATERAL_TUNING_NOISE_AWARE;
    const NoisePlan plan = NoisePlan::of(L, C);
    std::vector<float> noiseValues;
    double mn = DBL_MAX, mx = -DBL_MAX;
    PrefixCarry carry;
    forEachTile(L, tile, [&](const Box& core) {
        const Box box = core.grown(L, hs, hs + 1);
        const Layout B = box.layout();
        Field<WT> I, valid, grad;
        boxToPlanar(src, L, box, I, valid);
        forwardGradientField(B, I, valid, grad);
        Box local = core;
        for (int a = 0; a < D; a++)
        {
            local.lo[a] -= box.lo[a];
            local.hi[a] -= box.lo[a];
        }
        const bool firstAlongX = core.lo[D - 1] == 0;
        const int nextLo = std::max(0, core.hi[D - 1] - hs);
        PrefixCarry next;
        gradientAverageRange(B, grad, C, valid, sigmaSpace, local, firstAlongX ? nullptr : &carry,
                             nextLo - box.lo[D - 1], &next, mn, mx);
        carry.sum.swap(next.sum);
        carry.count.swap(next.count);
        if (noiseAware)
            noiseSamples(plan, L, B, box, core, I, valid, noiseValues);
    });
    const double spread = mx >= mn ? mx - mn : 0.0;
    const double noise = noiseAware ? noiseFromSamples(plan, noiseValues) : 0.0;
    return deriveParamsFromStats(D, sigmaSpace, beta, tuning, spread, noise, r, overrides);
}

/** The tiled mode: every tile is filtered with a halo of 2 windowRadius + 1 samples (more in the
fast mode, whose gradient cells read boxes beyond the window). The detail filter of a core sample
reads the signal, G_theta and the region radius within windowRadius; the region reads G_theta
within windowRadius of that; G_theta is right where the gradient is right within its reach, and
the gradient one sample before an artificial edge of the box. Along the innermost axis the box
starts at a multiple of kTileAlign samples: the 2-D gradient smoothing adds the weight of a pair to
its partner's sum in the order of the vector blocks of the line, so a tile's blocks must lie where
they lie in the whole signal for the sums to be the same bit for bit. */
enum { kTileAlign = 64 };   // a multiple of the lanes of any vector of floats or doubles

template<typename WT>
TrilateralParams runTiled(const Mat& src, Mat& dst, double sigmaSpace, double beta, int tuning,
                          const TrilateralParams& overrides, const FilterOptions& opt)
{
    const Layout L = Layout::of(src);
    const TrilateralParams P = tiledParams<WT>(src, L, opt.tileSize, sigmaSpace, beta, tuning, overrides);
    const int halo = (opt.fast ? fastGradientReach(P.windowRadius) : P.windowRadius) + P.windowRadius + 1;
    forEachTile(L, opt.tileSize, [&](const Box& core) {
        Box box = core.grown(L, halo, halo);
        box.lo[L.ndims - 1] -= box.lo[L.ndims - 1] % kTileAlign;
        const Layout B = box.layout();
        Field<WT> I, valid, grad, G, radius, out;
        boxToPlanar(src, L, box, I, valid);
        forwardGradientField(B, I, valid, grad);
        filterFields(B, I, valid, grad, P, opt.fast, G, radius, out);
        planarCoreToMat(out, valid, L, box, core, src, dst);
    });
    return P;
}

template<typename WT>
TrilateralParams run(const Mat& src, Mat& dst, double sigmaSpace, double beta, int tuning,
                     const TrilateralParams& overrides, const FilterOptions& opt, Maps* maps)
{
    const Layout L = Layout::of(src);
    if (opt.tileSize > 0 && L.ndims > 0)
    {
        bool oneTile = true;
        for (int a = 0; a < L.ndims; a++)
            oneTile = oneTile && L.size[a] <= opt.tileSize;
        if (!oneTile)
        {
            if (maps)
            {
                maps->gradient.release();
                maps->radius.release();
            }
            return runTiled<WT>(src, dst, sigmaSpace, beta, tuning, overrides, opt);
        }
    }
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
        Field<WT> grad;
        forwardGradientField(L, I, valid, grad);
        P = statsAndParams(L, I, valid, grad, sigmaSpace, beta, tuning, overrides);
        filterFields(L, I, valid, grad, P, opt.fast, G, radius, out);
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

//! Every argument check the filter needs, without mapping a UMat to the host.
void checkArguments(InputArray srcArr, double sigmaSpace, double beta, int tuning, const TrilateralParams& overrides)
{
    checkSignalType(srcArr.empty(), srcArr.depth(), srcArr.channels(), "src");
    checkSigmaSpace(sigmaSpace);
    checkBeta(beta);
    checkTuning(tuning);
    checkOverrides(overrides);
}

//! The input as a continuous Mat, after every argument check the filter needs.
Mat checkedSignal(InputArray srcArr, double sigmaSpace, double beta, int tuning, const TrilateralParams& overrides)
{
    checkArguments(srcArr, sigmaSpace, beta, tuning, overrides);
    Mat src = srcArr.getMat();
    checkSignal(src, "src");
    return src.isContinuous() ? src : src.clone();
}

bool overlaps(const Mat& a, const Mat& b)
{
    return a.datastart < b.dataend && b.datastart < a.dataend;
}

/** The OpenCL path: the parameters from the same statistics as the CPU path (on the host), the
stages on the device. */
//! Whether the OpenCL path takes the signal: a 2-D image of 2 x 2 or more, not CV_64F, untiled.
bool oclSuits(InputArray srcArr, const FilterOptions& opt)
{
    if (srcArr.dims() > 2 || srcArr.rows() < 2 || srcArr.cols() < 2 || srcArr.depth() == CV_64F)
        return false;
    return opt.tileSize == 0 || (srcArr.rows() <= opt.tileSize && srcArr.cols() <= opt.tileSize);
}

bool oclFilter(InputArray srcArr, OutputArray dstArr, double sigmaSpace, double beta, int tuning,
               const TrilateralParams& overrides, const FilterOptions& opt, Maps* maps, TrilateralParams& P)
{
    if (!oclSuits(srcArr, opt))
        return false;
    {
        const Mat host = srcArr.getUMat().getMat(ACCESS_READ);
        P = stages::deriveParams(host, sigmaSpace, beta, tuning, overrides);
    }
    UMat g, r;
    if (!oclTrilateralFilter(srcArr, dstArr, P, opt.fast, maps ? &g : nullptr, maps ? &r : nullptr))
        return false;
    if (maps)
    {
        maps->gradient.release();
        maps->radius.release();
        maps->ugradient = g;
        maps->uradius = r;
    }
    return true;
}

TrilateralParams filterImpl(InputArray srcArr, OutputArray dstArr, double sigmaSpace, double beta, int tuning,
                            const TrilateralParams& overrides, const FilterOptions& opt, Maps* maps)
{
    checkTileSize(opt.tileSize);
    checkArguments(srcArr, sigmaSpace, beta, tuning, overrides);
    if (srcArr.isUMat() && dstArr.isUMat())
    {
        TrilateralParams P;
        // OPENCV_TRILATERAL_OPENCL_STRICT=1 (the module's OpenCL test): a failure of the OpenCL
        // path is an error instead of a silent fall-back to the CPU path.
        static const bool strict = std::getenv("OPENCV_TRILATERAL_OPENCL_STRICT") != nullptr &&
                                   std::string(std::getenv("OPENCV_TRILATERAL_OPENCL_STRICT")) == "1";
        if (strict && ocl::useOpenCL() && oclSuits(srcArr, opt))
        {
            if (!oclFilter(srcArr, dstArr, sigmaSpace, beta, tuning, overrides, opt, maps, P))
                CV_Error(Error::OpenCLApiCallError, "the OpenCL path of trilateralFilter failed");
            return P;
        }
        CV_OCL_RUN_(true, oclFilter(srcArr, dstArr, sigmaSpace, beta, tuning, overrides, opt, maps, P), P)
    }
    Mat src = checkedSignal(srcArr, sigmaSpace, beta, tuning, overrides);
    // An output that shares memory with the input is written after the last read of the input,
    // but dst.create() may reallocate: keep the input alive through a header copy.
    dstArr.create(src.dims, src.size.p, src.type());
    Mat dst = dstArr.getMat();
    Mat target = dst.isContinuous() ? dst : Mat(src.dims, src.size.p, src.type());
    // Tiles are written while later tiles still read their halos from src.
    if (opt.tileSize > 0 && overlaps(src, target))
        src = src.clone();
    TrilateralParams P = src.depth() == CV_64F
        ? run<double>(src, target, sigmaSpace, beta, tuning, overrides, opt, maps)
        : run<float>(src, target, sigmaSpace, beta, tuning, overrides, opt, maps);
    if (target.data != dst.data)
        target.copyTo(dst);
    return P;
}

} // namespace
} // namespace impl

void trilateralFilter(InputArray src, OutputArray dst, double sigmaSpace, double beta, int tuning, bool fast,
                      int tileSize)
{
    impl::FilterOptions opt;
    opt.fast = fast;
    opt.tileSize = tileSize;
    impl::filterImpl(src, dst, sigmaSpace, beta, tuning, TrilateralParams(), opt, nullptr);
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
        used_ = impl::filterImpl(src, dst, sigmaSpace_, beta_, tuning_, overrides_, options_, &maps);
        gradient_ = maps.gradient;
        radius_ = maps.radius;
        ugradient_ = maps.ugradient;
        uradius_ = maps.uradius;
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

    bool getFast() const CV_OVERRIDE { return options_.fast; }
    void setFast(bool v) CV_OVERRIDE { options_.fast = v; }
    int getTileSize() const CV_OVERRIDE { return options_.tileSize; }
    void setTileSize(int v) CV_OVERRIDE { impl::checkTileSize(v); options_.tileSize = v; }

    TrilateralParams getUsedParams() const CV_OVERRIDE { return used_; }
    void getSmoothedGradient(OutputArray g) const CV_OVERRIDE
    {
        if (!ugradient_.empty())
            ugradient_.copyTo(g);
        else
            copyOrRelease(gradient_, g);
    }
    void getRegionRadius(OutputArray r) const CV_OVERRIDE
    {
        if (!uradius_.empty())
            uradius_.copyTo(r);
        else
            copyOrRelease(radius_, r);
    }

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
           << "maxRegionLevel" << overrides_.maxRegionLevel
           << "fast" << (int)options_.fast
           << "tileSize" << options_.tileSize;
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
        impl::readParam(fn, "tileSize", this, &TrilateralFilter::setTileSize);
        if (!fn["fast"].empty())   // written as an int
            setFast((int)fn["fast"] != 0);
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
    impl::FilterOptions options_;
    TrilateralParams used_;
    Mat gradient_, radius_;
    UMat ugradient_, uradius_;   //!< the maps of a call that ran on OpenCL
};

} // namespace

Ptr<TrilateralFilter> TrilateralFilter::create() { return createTrilateralFilter(); }

Ptr<TrilateralFilter> createTrilateralFilter(double sigmaSpace, double beta, int tuning)
{
    return makePtr<TrilateralFilterImpl>(sigmaSpace, beta, tuning);
}

}} // namespace cv::trilateral
