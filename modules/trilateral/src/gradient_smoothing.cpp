// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// Stage 1: bilateral smoothing of the gradient field, Eqs. 4-5, giving G_theta.

#include "precomp.hpp"
#include "stages_impl.hpp"
#include "window.hpp"

namespace cv {
namespace trilateral {
namespace impl {

template<typename WT>
void smoothGradientField(const Layout& L, const Field<WT>& grad, int channels, const Field<WT>& valid,
                         double sigmaSpace, double sigmaGradient, int windowRadius, Field<WT>& out)
{
    const int K = grad.components, W = L.width();
    const size_t n = L.total;
    out.create(K, n);
    const Window<WT> window(L, sigmaSpace, windowRadius);
    const kernels::KernelTable<WT>& kern = kernels::table<WT>();
    const WT negInv = (WT)negInvTwoSigma2(sigmaGradient, channels);

    forEachChunk(L, window, K + 1, [&](size_t line, int x0, int x1, const LineTaps<WT>& taps, WT* scratch) {
        kernels::GradientRowArgs<WT> a;
        a.grad = grad.data;
        a.out = out.data;
        a.valid = valid.empty() ? nullptr : valid.data;
        a.scratch = scratch;
        a.total = n;
        a.lineStart = (ptrdiff_t)(line * W);
        a.K = K;
        a.width = W;
        a.x0 = x0;
        a.x1 = x1;
        a.taps = taps.all();
        a.negInvTwoSigma2 = negInv;
        kern.smoothGradientRow(a);
        if (!valid.empty())
            for (int x = x0; x < x1; x++)
                if (valid.data[a.lineStart + x] == 0)
                    for (int k = 0; k < K; k++)
                        out.data[(size_t)k * n + a.lineStart + x] = 0;
    });
}

template void smoothGradientField<float>(const Layout&, const Field<float>&, int, const Field<float>&, double, double, int, Field<float>&);
template void smoothGradientField<double>(const Layout&, const Field<double>&, int, const Field<double>&, double, double, int, Field<double>&);

} // namespace impl

namespace stages {

namespace {
template<typename WT>
void smoothGradientT(const Mat& gradMat, OutputArray dst, int channels, double sigmaSpace, double sigmaGradient,
                     int windowRadius, InputArray validArr)
{
    using namespace impl;
    const Layout L = Layout::of(gradMat);
    Field<WT> grad, valid, out;
    matToPlanar(gradMat, grad);
    validityToPlanar(validArr, gradMat, valid);
    zeroInvalid(grad, valid);
    smoothGradientField(L, grad, channels, valid, sigmaSpace, sigmaGradient, windowRadius, out);
    planarToMat(out, gradMat, dst);
}
} // namespace

void smoothGradient(InputArray gradArr, OutputArray gtheta, int channels, double sigmaSpace,
                    double sigmaGradient, int windowRadius, InputArray valid)
{
    Mat grad = gradArr.getMat();
    CV_Assert(!grad.empty());
    CV_CheckDepth(grad.depth(), grad.depth() == CV_32F || grad.depth() == CV_64F, "grad must be CV_32F or CV_64F");
    const impl::Layout L = impl::Layout::of(grad);
    CV_CheckGE(L.ndims, 1, "grad must have at least one axis of size > 1");
    CV_CheckGE(channels, 1, "channels must be >= 1");
    CV_CheckEQ(grad.channels(), channels * L.ndims, "grad must have channels * (number of spatial axes) channels");
    impl::checkSigmaSpace(sigmaSpace);
    CV_Check(sigmaGradient, sigmaGradient >= 0 && cvIsInf(sigmaGradient) == 0 && cvIsNaN(sigmaGradient) == 0,
             "sigmaGradient must be finite and >= 0");
    CV_CheckGE(windowRadius, 0, "windowRadius must be >= 0");
    if (grad.depth() == CV_64F)
        smoothGradientT<double>(grad, gtheta, channels, sigmaSpace, sigmaGradient, windowRadius, valid);
    else
        smoothGradientT<float>(grad, gtheta, channels, sigmaSpace, sigmaGradient, windowRadius, valid);
}

} // namespace stages
}} // namespace cv::trilateral
