// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The OpenCL path of trilateralFilter (T-API: cv::UMat in and out) for 2-D images: the
// parameters derived on the host as in the CPU path, the stages in src/opencl/trilateral.cl.

#include "precomp.hpp"
#include "ocl_filter.hpp"
#include "fast_filter.hpp"
#include "stages_impl.hpp"
#include "window.hpp"

#ifdef HAVE_OPENCL
#include "opencv2/core/ocl.hpp"
#include "opencl_kernels_trilateral.hpp"
#endif

namespace cv {
namespace trilateral {
namespace impl {

#ifdef HAVE_OPENCL

namespace {

//! A continuous device buffer of `count` elements of `type` (CV_32F or CV_32S).
UMat buffer(size_t count, int type)
{
    return UMat(1, (int)std::max<size_t>(1, count), type);
}

UMat upload(const std::vector<int>& v)
{
    UMat u;
    Mat(1, (int)v.size(), CV_32S, const_cast<int*>(v.data())).copyTo(u);
    return u;
}

UMat upload(const std::vector<float>& v)
{
    UMat u;
    Mat(1, (int)v.size(), CV_32F, const_cast<float*>(v.data())).copyTo(u);
    return u;
}

//! The taps of a Window as device tables: x and y offsets, log2 of the domain weights.
struct DeviceTaps
{
    UMat dx, dy, logWeight, cheb;
    std::vector<int> endForRadius;   //!< taps with Chebyshev norm (ring) <= h

    explicit DeviceTaps(const Window<float>& w)
    {
        std::vector<int> x(w.count()), y(w.count());
        std::vector<float> c(w.count()), h(w.count());
        endForRadius.assign(w.radius + 1, 0);
        for (int t = 0; t < w.count(); t++)
        {
            x[t] = w.dx[t];
            y[t] = w.outer[t];   // D = 2: the one outer axis is y
            c[t] = w.logWeight[t];
            h[t] = w.cheb[t];
            endForRadius[(int)w.cheb[t]] = t + 1;
        }
        for (int h = 1; h <= w.radius; h++)
            endForRadius[h] = std::max(endForRadius[h], endForRadius[h - 1]);
        dx = upload(x);
        dy = upload(y);
        logWeight = upload(c);
        cheb = upload(h);
    }
};

class Program
{
public:
    explicit Program(int channels)
        : opts_(format("-D C=%d -D K=%d", channels, 2 * channels))
    {
    }
    ocl::Kernel kernel(const char* name) const
    {
        return ocl::Kernel(name, ocl::trilateral::trilateral_oclsrc, opts_);
    }

private:
    String opts_;
};

//! Samples per work-item along x of the kernels that work on vectors (VW in trilateral.cl).
enum { kVectorWidth = 8 };

/** Runs a kernel over the image: one work-item per sample, or per kVectorWidth samples along x
for the vector kernels; work-items past the image return at once. */
bool run(ocl::Kernel& k, int W, int H, bool vector = false)
{
    const size_t items = vector ? ((size_t)W + kVectorWidth - 1) / kVectorWidth : (size_t)W;
    size_t global[2] = {items, (size_t)H};
    return !k.empty() && k.run(2, global, nullptr, false);
}

} // namespace

bool oclTrilateralFilter(InputArray srcArr, OutputArray dstArr, const TrilateralParams& P, bool fast, UMat* gradient,
                         UMat* radiusMap)
{
    const int type = srcArr.type(), depth = CV_MAT_DEPTH(type), C = CV_MAT_CN(type);
    const Size size = srcArr.size();
    const int W = size.width, H = size.height;
    const size_t n = (size_t)W * H;
    if (srcArr.dims() > 2 || W < 2 || H < 2 || depth == CV_64F || C > 4 || n > (size_t)INT_MAX / (2 * 4 + 2))
        return false;
    const int K = 2 * C;
    const Program prog(C);

    UMat src32;
    srcArr.getUMat().convertTo(src32, CV_32F);
    if (!src32.isContinuous())
        src32 = src32.clone();
    UMat I = buffer(C * n, CV_32F), valid = buffer(n, CV_32F), grad = buffer(K * n, CV_32F);
    {
        ocl::Kernel k = prog.kernel("prepare");
        k.args(ocl::KernelArg::PtrReadOnly(src32), ocl::KernelArg::PtrWriteOnly(I), ocl::KernelArg::PtrWriteOnly(valid), W, H);
        if (!run(k, W, H))
            return false;
        ocl::Kernel g = prog.kernel("gradient");
        g.args(ocl::KernelArg::PtrReadOnly(I), ocl::KernelArg::PtrReadOnly(valid), ocl::KernelArg::PtrWriteOnly(grad), W, H);
        if (!run(g, W, H))
            return false;
    }

    // The windows of the CPU path, on the image's layout.
    Layout L;
    L.ndims = 2;
    L.size[0] = H;
    L.size[1] = W;
    L.step[0] = W;
    L.step[1] = 1;
    L.total = n;
    const int r = P.windowRadius;
    const FastCells cells = FastCells::defaults();
    const Window<float> window = fast ? Window<float>(L, P.sigmaSpace, r, cells) : Window<float>(L, P.sigmaSpace, r);
    const DeviceTaps taps(window);

    // Without missing samples the tap loops skip the validity (as the CPU path does).
    const int masked = countNonZero(valid) < (int)n ? 1 : 0;

    // Stage 1: the sums of Eqs. 4-5 over every tap (exact) or ring by ring (fast), with the CPU
    // path's factors of the exponent.
    UMat sums = buffer((K + 1) * n, CV_32F);
    sums.setTo(Scalar::all(0));
    const float S2 = (float)(-0.5 / negInvTwoSigma2(P.sigmaGradient, C));
    const float gradScale = (float)(negInvTwoSigma2(P.sigmaGradient, C) * kLog2e);
    const float cellScale = (float)(-0.5 * kLog2e);
    std::vector<FastRing> rings;
    if (fast)
        rings = fastRings(window, cells);
    else
        rings.push_back(FastRing{0, window.count(), 1});
    // The fast mode's rings of cells read the moments of the gradient boxed over their cell (as
    // the CPU path: the box along y, then along x): the moments once per call, the box per ring.
    UMat moments, boxedY, boxed;
    if (std::any_of(rings.begin(), rings.end(), [](const FastRing& ring) { return ring.box > 1; }))
    {
        moments = buffer((K + 2) * n, CV_32F);
        boxedY = buffer((K + 2) * n, CV_32F);
        boxed = buffer((K + 2) * n, CV_32F);
        ocl::Kernel init = prog.kernel("moments_init");
        init.args(ocl::KernelArg::PtrReadOnly(grad), ocl::KernelArg::PtrReadOnly(valid),
                  ocl::KernelArg::PtrWriteOnly(moments), W, H);
        if (!run(init, W, H))
            return false;
    }
    for (const FastRing& ring : rings)
    {
        if (ring.box <= 1)
        {
            ocl::Kernel k = prog.kernel("smooth_taps");
            k.args(ocl::KernelArg::PtrReadOnly(grad), ocl::KernelArg::PtrReadOnly(valid), ocl::KernelArg::PtrReadWrite(sums),
                   ocl::KernelArg::PtrReadOnly(taps.dx), ocl::KernelArg::PtrReadOnly(taps.dy),
                   ocl::KernelArg::PtrReadOnly(taps.logWeight), ring.begin, ring.end - ring.begin, W, H,
                   fast ? cellScale : gradScale, fast ? 1.0f / S2 : 1.0f, masked);
            if (!run(k, W, H, true))
                return false;
            continue;
        }
        for (int axis = 0; axis < 2; axis++)
        {
            ocl::Kernel b = prog.kernel("box_sum");
            b.args(ocl::KernelArg::PtrReadOnly(axis ? boxedY : moments), ocl::KernelArg::PtrWriteOnly(axis ? boxed : boxedY),
                   W, H, ring.box / 2, axis);
            if (!run(b, W, H, true))
                return false;
        }
        ocl::Kernel norm = prog.kernel("moments_normalize");
        norm.args(ocl::KernelArg::PtrReadWrite(boxed), W, H, (float)(1.0 / ((double)ring.box * ring.box)));
        if (!run(norm, W, H))
            return false;
        ocl::Kernel k = prog.kernel("smooth_moments");
        k.args(ocl::KernelArg::PtrReadOnly(grad), ocl::KernelArg::PtrReadOnly(boxed), ocl::KernelArg::PtrReadWrite(sums),
               ocl::KernelArg::PtrReadOnly(taps.dx), ocl::KernelArg::PtrReadOnly(taps.dy),
               ocl::KernelArg::PtrReadOnly(taps.logWeight), ring.begin, ring.end - ring.begin, W, H, S2);
        if (!run(k, W, H, true))
            return false;
    }
    UMat G = buffer(K * n, CV_32F);
    {
        ocl::Kernel k = prog.kernel("smooth_finish");
        k.args(ocl::KernelArg::PtrReadOnly(sums), ocl::KernelArg::PtrReadOnly(valid), ocl::KernelArg::PtrWriteOnly(G), W, H);
        if (!run(k, W, H))
            return false;
    }
    sums.release();
    grad.release();

    // Stage 2: the min-max stack, component by component.
    const int top = std::min(P.maxRegionLevel, stages::stackTopLevel(r));
    UMat best = buffer(n, CV_32S);
    best.setTo(Scalar::all(std::max(top, 0)));
    if (top > 0)
    {
        UMat mnA = buffer(n, CV_32F), mxA = buffer(n, CV_32F), mnB = buffer(n, CV_32F), mxB = buffer(n, CV_32F);
        for (int k = 0; k < K; k++)
        {
            ocl::Kernel init = prog.kernel("stack_init");
            init.args(ocl::KernelArg::PtrReadOnly(G), ocl::KernelArg::PtrReadOnly(valid), ocl::KernelArg::PtrWriteOnly(mnA),
                      ocl::KernelArg::PtrWriteOnly(mxA), W, H, k);
            if (!run(init, W, H))
                return false;
            for (int level = 1; level <= top; level++)
            {
                const int d = stages::stackLevelRadius(level, r) - stages::stackLevelRadius(level - 1, r);
                ocl::Kernel a = prog.kernel("stack_level");
                a.args(ocl::KernelArg::PtrReadOnly(mnA), ocl::KernelArg::PtrReadOnly(mxA), ocl::KernelArg::PtrWriteOnly(mnB),
                       ocl::KernelArg::PtrWriteOnly(mxB), ocl::KernelArg::PtrReadOnly(G), ocl::KernelArg::PtrReadWrite(best),
                       W, H, k, d, level, (float)P.regionThreshold);
                if (!run(a, W, H, true))
                    return false;
                std::swap(mnA, mnB);
                std::swap(mxA, mxB);
            }
        }
    }
    std::vector<int> levelRadius(std::max(top, 0) + 1);
    for (int l = 0; l <= std::max(top, 0); l++)
        levelRadius[l] = stages::stackLevelRadius(l, r);
    const UMat uLevelRadius = upload(levelRadius);
    UMat radius = buffer(n, CV_32S);
    {
        ocl::Kernel k = prog.kernel("region_radius");
        k.args(ocl::KernelArg::PtrReadOnly(best), ocl::KernelArg::PtrReadOnly(valid), ocl::KernelArg::PtrReadOnly(uLevelRadius),
               ocl::KernelArg::PtrWriteOnly(radius), W, H);
        if (!run(k, W, H))
            return false;
    }

    // Stage 3: the detail filter, then the output in the input's type.
    UMat out = buffer(C * n, CV_32F), packed(H, W, CV_32FC(C));
    {
        const UMat end = upload(taps.endForRadius);
        ocl::Kernel k = prog.kernel("detail");
        k.args(ocl::KernelArg::PtrReadOnly(I), ocl::KernelArg::PtrReadOnly(G), ocl::KernelArg::PtrReadOnly(radius),
               ocl::KernelArg::PtrReadOnly(valid), ocl::KernelArg::PtrWriteOnly(out), ocl::KernelArg::PtrReadOnly(taps.dx),
               ocl::KernelArg::PtrReadOnly(taps.dy), ocl::KernelArg::PtrReadOnly(taps.logWeight),
               ocl::KernelArg::PtrReadOnly(taps.cheb), ocl::KernelArg::PtrReadOnly(end), W, H,
               (float)(negInvTwoSigma2(P.sigmaRange, C) * kLog2e), masked);
        if (!run(k, W, H, true))
            return false;
        ocl::Kernel f = prog.kernel("finish");
        f.args(ocl::KernelArg::PtrReadOnly(out), ocl::KernelArg::PtrReadOnly(valid), ocl::KernelArg::PtrReadOnly(src32),
               ocl::KernelArg::PtrWriteOnly(packed), W, H);
        if (!run(f, W, H))
            return false;
    }
    if (gradient)
    {
        // Planar -> interleaved CV_32FC(K), the layout of getSmoothedGradient.
        std::vector<UMat> planes(K);
        for (int k = 0; k < K; k++)
            planes[k] = G.colRange((int)(k * n), (int)((k + 1) * n)).reshape(1, H);
        merge(planes, *gradient);
    }
    if (radiusMap)
        radius.reshape(1, H).copyTo(*radiusMap);
    dstArr.create(size, type);
    packed.convertTo(dstArr, depth);
    return true;
}

#else

bool oclTrilateralFilter(InputArray, OutputArray, const TrilateralParams&, bool, UMat*, UMat*)
{
    return false;
}

#endif

}}} // namespace cv::trilateral::impl
