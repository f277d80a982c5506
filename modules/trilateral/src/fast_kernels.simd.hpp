// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The inner loop of the fast mode's gradient smoothing (fast_filter.cpp): the terms of the cells
// of one ring added to the sums of one chunk of a line. Included once per instruction set with
// TRILATERAL_FAST_ISA naming the namespace. Away from the line's ends the samples go in register
// blocks with the taps inside; every sample gets the same operations in the same order on both
// paths, so that results do not depend on where a chunk or a tile starts.

#ifndef TRILATERAL_FAST_ISA
#error "define TRILATERAL_FAST_ISA before including fast_kernels.simd.hpp"
#endif

#include "fast_kernels.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>

#if defined(__GNUC__) && !defined(__clang__)
#  define TRI_FAST_INLINE inline __attribute__((always_inline))
#  define TRI_FAST_IVDEP _Pragma("GCC ivdep")
#elif defined(__clang__)
#  define TRI_FAST_INLINE inline __attribute__((always_inline))
#  define TRI_FAST_IVDEP _Pragma("clang loop vectorize(assume_safety)")
#else
#  define TRI_FAST_INLINE inline
#  define TRI_FAST_IVDEP
#endif

namespace cv {
namespace trilateral {
namespace impl {
namespace fastk {
namespace TRILATERAL_FAST_ISA {
namespace {

// exp(x) for x <= 0: the polynomial of the exact filter's kernels (kernels.simd.hpp).
TRI_FAST_INLINE float expNegative(float x)
{
    x = x < -87.0f ? -87.0f : x;
    const float magic = 12582912.0f;                       // 1.5 * 2^23
    const float t = x * 1.44269504088896341f + magic;
    const float fn = t - magic;
    uint32_t bits;
    const float biased = t + 127.0f;
    std::memcpy(&bits, &biased, sizeof(bits));
    bits <<= 23;
    float scale;
    std::memcpy(&scale, &bits, sizeof(scale));
    float r = x - fn * 0.693359375f;
    r = r - fn * -2.12194440e-4f;
    float p = 1.9875691500e-4f;
    p = p * r + 1.3981999507e-3f;
    p = p * r + 8.3334519073e-3f;
    p = p * r + 4.1665795894e-2f;
    p = p * r + 1.6666665459e-1f;
    p = p * r + 5.0000001201e-1f;
    return (p * r * r + r + 1.0f) * scale;
}

TRI_FAST_INLINE double expNegative(double x)
{
    return std::exp(x < -708.0 ? -708.0 : x);
}

enum { kMaxK = 4 * 32 };

/** The term of one tap for one sample: its weight e (returned) and the weighted gradient
contributions val[k]. mu: the cell's mean gradient (the gradient itself for a point cell),
m2: the mean squared norm over the cell's box, frac: the share of the box inside the signal. */
template<typename WT, int KC, bool MOMENTS, bool FRAC>
TRI_FAST_INLINE WT term(int K, WT c, WT S2, WT invS2, WT invK, const WT* mu, const WT* cen, WT m2, WT frac, WT* val)
{
    WT d2 = 0, mm = 0;
    for (int k = 0; k < K; k++)
    {
        const WT e = mu[k] - cen[k];
        d2 += e * e;
        mm += mu[k] * mu[k];
    }
    WT f = 1, inv = invS2, pw = 1;
    if (MOMENTS)
    {
        // The box's gradients as an isotropic Gaussian N(mu, tau^2) around their mean: the expected
        // range weight and weighted gradient in closed form.
        const WT d = m2 - mm;
        const WT tau2 = d > 0 ? d * invK : (WT)0;
        inv = (WT)1 / (S2 + tau2);
        f = S2 * inv;
        for (int k = 1; k < K; k += 2)
            pw *= f;
        if (K % 2)
            pw *= std::sqrt(f);
    }
    WT e = c * pw * expNegative((WT)-0.5 * d2 * inv);
    if (FRAC)
        e *= frac;
    for (int k = 0; k < K; k++)
        val[k] = e * (f * mu[k] + (1 - f) * cen[k]);
    (void)KC;
    return e;
}

template<typename WT>
TRI_FAST_INLINE bool tapRange(int x0, int x1, int width, int dx, int& lo, int& hi)
{
    lo = (x0 > -dx ? x0 : -dx) - x0;
    const int e = width - dx;
    hi = (x1 < e ? x1 : e) - x0;
    return lo < hi;
}

// The samples [s0, s1) of the chunk, tap outer and samples inner.
template<typename WT, int KC, bool MOMENTS, bool FRAC>
void ringSpan(const RingRowArgs<WT>& a, int s0, int s1)
{
    const int K = KC > 0 ? KC : a.K;
    enum { kK = KC > 0 ? KC : kMaxK };
    const ptrdiff_t base = a.lineStart + a.x0;
    const WT invS2 = (WT)1 / a.S2, invK = (WT)1 / (WT)K;
    for (int t = 0; t < a.count; t++)
    {
        int lo, hi;
        if (!tapRange<WT>(a.x0, a.x1, a.width, a.dx[t], lo, hi))
            continue;
        lo = lo > s0 ? lo : s0;
        hi = hi < s1 ? hi : s1;
        const ptrdiff_t off = base + a.delta[t];
        const WT c = a.weight[t];
        TRI_FAST_IVDEP
        for (int j = lo; j < hi; j++)
        {
            WT mu[kK], cen[kK], val[kK];
            for (int k = 0; k < K; k++)
            {
                mu[k] = a.field[(size_t)k * a.total + off + j];
                cen[k] = a.grad[(size_t)k * a.total + base + j];
            }
            const WT m2 = MOMENTS ? a.m2[off + j] : (WT)0;
            const WT fr = FRAC ? a.frac[off + j] : (WT)1;
            const WT e = term<WT, KC, MOMENTS, FRAC>(K, c, a.S2, invS2, invK, mu, cen, m2, fr, val);
            a.sums[base + j] += e;
            for (int k = 0; k < K; k++)
                a.sums[(size_t)(k + 1) * a.total + base + j] += val[k];
        }
    }
}

// The samples [b0, b1), whole register blocks with every tap inside: the sums of a block stay in
// registers across the taps, each sample adding the same terms in the same order as ringSpan.
template<typename WT, int KC, bool MOMENTS, bool FRAC>
void ringBlocks(const RingRowArgs<WT>& a, int b0, int b1)
{
    enum { B = 32 / (int)sizeof(WT) };
    const ptrdiff_t base = a.lineStart + a.x0;
    const WT invS2 = (WT)1 / a.S2, invK = (WT)1 / (WT)KC;
    for (int j0 = b0; j0 < b1; j0 += B)
    {
        WT cen[KC][B], acc[KC][B], sumW[B];
        for (int j = 0; j < B; j++)
            sumW[j] = a.sums[base + j0 + j];
        for (int k = 0; k < KC; k++)
            for (int j = 0; j < B; j++)
            {
                cen[k][j] = a.grad[(size_t)k * a.total + base + j0 + j];
                acc[k][j] = a.sums[(size_t)(k + 1) * a.total + base + j0 + j];
            }
        for (int t = 0; t < a.count; t++)
        {
            const ptrdiff_t off = base + a.delta[t] + j0;
            const WT c = a.weight[t];
            for (int j = 0; j < B; j++)
            {
                WT mu[KC], ce[KC], val[KC];
                for (int k = 0; k < KC; k++)
                {
                    mu[k] = a.field[(size_t)k * a.total + off + j];
                    ce[k] = cen[k][j];
                }
                const WT m2 = MOMENTS ? a.m2[off + j] : (WT)0;
                const WT fr = FRAC ? a.frac[off + j] : (WT)1;
                const WT e = term<WT, KC, MOMENTS, FRAC>(KC, c, a.S2, invS2, invK, mu, ce, m2, fr, val);
                sumW[j] += e;
                for (int k = 0; k < KC; k++)
                    acc[k][j] += val[k];
            }
        }
        for (int j = 0; j < B; j++)
            a.sums[base + j0 + j] = sumW[j];
        for (int k = 0; k < KC; k++)
            for (int j = 0; j < B; j++)
                a.sums[(size_t)(k + 1) * a.total + base + j0 + j] = acc[k][j];
    }
}

template<typename WT, int KC, bool MOMENTS, bool FRAC>
void ringRowT(const RingRowArgs<WT>& a)
{
    enum { B = 32 / (int)sizeof(WT) };
    const int n = a.x1 - a.x0;
    int b0 = 0, b1 = n;
    bool blocked = KC > 0;
    for (int t = 0; t < a.count && blocked; t++)
    {
        int lo, hi;
        blocked = tapRange<WT>(a.x0, a.x1, a.width, a.dx[t], lo, hi);
        b0 = lo > b0 ? lo : b0;
        b1 = hi < b1 ? hi : b1;
    }
    if (blocked && b1 - b0 >= B)
    {
        b1 = b0 + (b1 - b0) / B * B;
        ringSpan<WT, KC, MOMENTS, FRAC>(a, 0, b0);
        ringBlocks<WT, (KC > 0 ? KC : 1), MOMENTS, FRAC>(a, b0, b1);
        ringSpan<WT, KC, MOMENTS, FRAC>(a, b1, n);
    }
    else
        ringSpan<WT, KC, MOMENTS, FRAC>(a, 0, n);
}

template<typename WT, int KC>
void ringRowK(const RingRowArgs<WT>& a)
{
    if (a.m2)
        ringRowT<WT, KC, true, true>(a);
    else if (a.frac)
        ringRowT<WT, KC, false, true>(a);
    else
        ringRowT<WT, KC, false, false>(a);
}

template<typename WT>
void ringRow(const RingRowArgs<WT>& a)
{
    switch (a.K)
    {
    case 1: ringRowK<WT, 1>(a); break;
    case 2: ringRowK<WT, 2>(a); break;
    case 3: ringRowK<WT, 3>(a); break;
    case 4: ringRowK<WT, 4>(a); break;
    case 6: ringRowK<WT, 6>(a); break;
    case 8: ringRowK<WT, 8>(a); break;
    default: ringRowK<WT, 0>(a); break;
    }
}

} // namespace

void ringRow32f(const RingRowArgs<float>& a) { ringRow<float>(a); }
void ringRow64f(const RingRowArgs<double>& a) { ringRow<double>(a); }

} // namespace TRILATERAL_FAST_ISA
}}}} // namespace cv::trilateral::impl::fastk

#undef TRI_FAST_INLINE
#undef TRI_FAST_IVDEP
