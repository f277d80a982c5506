// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// Stage 3: the detail filter against the plane tilted by G_theta, Eqs. 6-9, restricted to the
// adaptive region of stage 2.

#include "precomp.hpp"
#include "stages_impl.hpp"
#include "window.hpp"

namespace cv {
namespace trilateral {
namespace impl {

template<typename WT>
void filterDetailOverWindow(const Layout& L, const Field<WT>& src, const Field<WT>& gtheta, const Field<WT>& radius,
                            const Field<WT>& valid, const Window<WT>& window, double sigmaRange, Field<WT>& out)
{
    const int C = src.components, D = L.ndims, W = L.width();
    const size_t n = L.total;
    CV_Assert(gtheta.components == C * D && radius.components == 1);
    out.create(C, n);
    const WT scale = (WT)(negInvTwoSigma2(sigmaRange, C) * kLog2e);

    forEachChunk(L, window, [&](size_t line, int x0, int x1, const LineTaps<WT>& taps) {
        const ptrdiff_t lineStart = (ptrdiff_t)(line * W);
        // Only taps inside the largest region of the chunk can have a non-zero weight.
        int hmax = -1;
        for (int x = x0; x < x1; x++)
            hmax = std::max(hmax, (int)radius.data[lineStart + x]);
        if (hmax < 0)
            return;   // every sample of the chunk is missing: fromPlanar restores them
        kernels::DetailRowArgs<WT> a;
        a.src = src.data;
        a.grad = gtheta.data;
        a.radius = radius.data;
        a.out = out.data;
        a.valid = valid.empty() ? nullptr : valid.data;
        a.total = n;
        a.lineStart = lineStart;
        a.C = C;
        a.D = D;
        a.width = W;
        a.x0 = x0;
        a.x1 = x1;
        a.taps = taps.row(taps.endForRadius[std::min(hmax, window.radius)]);
        a.rangeScale = scale;
        kernels::filterDetailRow(a);
    });
}

template<typename WT>
void filterDetailField(const Layout& L, const Field<WT>& src, const Field<WT>& gtheta, const Field<WT>& radius,
                       const Field<WT>& valid, double sigmaSpace, double sigmaRange, int windowRadius,
                       Field<WT>& out)
{
    filterDetailOverWindow(L, src, gtheta, radius, valid, Window<WT>(L, sigmaSpace, windowRadius), sigmaRange, out);
}

template void filterDetailOverWindow<float>(const Layout&, const Field<float>&, const Field<float>&,
                                            const Field<float>&, const Field<float>&, const Window<float>&, double,
                                            Field<float>&);
template void filterDetailOverWindow<double>(const Layout&, const Field<double>&, const Field<double>&,
                                             const Field<double>&, const Field<double>&, const Window<double>&, double,
                                             Field<double>&);
template void filterDetailField<float>(const Layout&, const Field<float>&, const Field<float>&, const Field<float>&,
                                       const Field<float>&, double, double, int, Field<float>&);
template void filterDetailField<double>(const Layout&, const Field<double>&, const Field<double>&, const Field<double>&,
                                        const Field<double>&, double, double, int, Field<double>&);

} // namespace impl

namespace stages {

namespace {
template<typename WT>
void filterDetailT(const Mat& srcMat, const Mat& gMat, const Mat& rMat, OutputArray dstArr, double sigmaSpace,
                   double sigmaRange, int windowRadius, InputArray validArr)
{
    using namespace impl;
    const Layout L = Layout::of(srcMat);
    Field<WT> I, G, R, valid, out;
    matToPlanar(srcMat, I);
    matToPlanar(gMat, G);
    Mat r = rMat.isContinuous() ? rMat : rMat.clone();
    R.create(1, L.total);
    for (size_t i = 0; i < L.total; i++)
        R.data[i] = (WT)std::min(r.ptr<int>()[i], windowRadius);
    validityToPlanar(validArr, srcMat, valid);
    zeroInvalid(I, valid);
    zeroInvalid(G, valid);
    filterDetailField(L, I, G, R, valid, sigmaSpace, sigmaRange, windowRadius, out);
    if (!valid.empty())
        for (size_t i = 0; i < L.total; i++)
            if (valid.data[i] == 0)
                for (int c = 0; c < I.components; c++)
                    out.plane(c)[i] = I.plane(c)[i];
    planarToMat(out, srcMat, dstArr);
}
} // namespace

void filterDetail(InputArray srcArr, InputArray gthetaArr, InputArray radiusArr, OutputArray dst,
                  double sigmaSpace, double sigmaRange, int windowRadius, InputArray valid)
{
    Mat src = srcArr.getMat(), g = gthetaArr.getMat(), r = radiusArr.getMat();
    CV_Assert(!src.empty());
    CV_CheckDepth(src.depth(), src.depth() == CV_32F || src.depth() == CV_64F, "src must be CV_32F or CV_64F");
    CV_CheckEQ(g.depth(), src.depth(), "gtheta must have the depth of src");
    CV_CheckLE(src.channels(), 4, "src must have 1 to 4 channels");
    const impl::Layout L = impl::Layout::of(src);
    CV_CheckGE(L.ndims, 1, "src must have at least one axis of size > 1");
    CV_CheckEQ(g.channels(), src.channels() * L.ndims, "gtheta must have channels(src) * (number of spatial axes) channels");
    CV_CheckTypeEQ(r.type(), CV_32SC1, "radius must be CV_32SC1");
    impl::checkSameSignal(g, src, "gtheta", "src");
    impl::checkSameSignal(r, src, "radius", "src");
    impl::checkSigmaSpace(sigmaSpace);
    CV_Check(sigmaRange, impl::isFinite(sigmaRange) && sigmaRange >= 0,
             "sigmaRange must be finite and >= 0");
    CV_CheckGE(windowRadius, 0, "windowRadius must be >= 0");
    if (src.depth() == CV_64F)
        filterDetailT<double>(src, g, r, dst, sigmaSpace, sigmaRange, windowRadius, valid);
    else
        filterDetailT<float>(src, g, r, dst, sigmaSpace, sigmaRange, windowRadius, valid);
}

} // namespace stages
}} // namespace cv::trilateral
