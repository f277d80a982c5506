// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// Inner loops of the trilateral filter. Included once per instruction set by kernels_<isa>.cpp
// with TRILATERAL_ISA naming the namespace; the loops are written so that the compiler
// vectorises them along the innermost axis (no exp() call per tap). Away from the ends of a line
// the samples go in register blocks with the taps inside; near the ends, and for channel counts
// without a compiled-in kernel, tap outer and samples inner.

#ifndef TRILATERAL_ISA
#error "define TRILATERAL_ISA before including kernels.simd.hpp"
#endif

#include "kernels.hpp"
#include <cstdint>
#include <cstring>

#if defined(__GNUC__)
#  define TRI_INLINE inline __attribute__((always_inline))
#  if defined(__clang__)
#    define TRI_IVDEP _Pragma("clang loop vectorize(assume_safety)")
#  else
#    define TRI_IVDEP _Pragma("GCC ivdep")
#  endif
#else
#  define TRI_INLINE inline
#  define TRI_IVDEP
#endif

namespace cv {
namespace trilateral {
namespace kernels {
namespace TRILATERAL_ISA {
namespace {

// exp(x) for x <= 0 (clamped below so that the result stays a normal number): Cody-Waite range
// reduction and a polynomial, with 2^n built in the exponent bits. The rounding to nearest uses
// the 1.5*2^m trick, so no float-to-int conversion is needed and every step vectorises.
TRI_INLINE float expNeg(float x)
{
    x = x < -87.0f ? -87.0f : x;
    const float magic = 12582912.0f;                       // 1.5 * 2^23
    const float t = x * 1.44269504088896341f + magic;      // low mantissa bits hold round(x*log2(e))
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

TRI_INLINE double expNeg(double x)
{
    x = x < -708.0 ? -708.0 : x;
    const double magic = 6755399441055744.0;               // 1.5 * 2^52
    const double t = x * 1.4426950408889634074 + magic;
    const double fn = t - magic;
    uint64_t bits;
    const double biased = t + 1023.0;
    std::memcpy(&bits, &biased, sizeof(bits));
    bits <<= 52;
    double scale;
    std::memcpy(&scale, &bits, sizeof(scale));
    double r = x - fn * 6.93145751953125e-1;
    r = r - fn * 1.42860682030941723212e-6;
    // Taylor series to degree 12: |r| <= 0.347 keeps the truncation below 2e-16.
    double p = 1.0 / 479001600.0;
    p = p * r + 1.0 / 39916800.0;
    p = p * r + 1.0 / 3628800.0;
    p = p * r + 1.0 / 362880.0;
    p = p * r + 1.0 / 40320.0;
    p = p * r + 1.0 / 5040.0;
    p = p * r + 1.0 / 720.0;
    p = p * r + 1.0 / 120.0;
    p = p * r + 1.0 / 24.0;
    p = p * r + 1.0 / 6.0;
    p = p * r + 0.5;
    p = p * r + 1.0;
    p = p * r + 1.0;
    return p * scale;
}

// Valid sample range [lo, hi) of the chunk, relative to x0, for a tap with innermost offset dx.
TRI_INLINE bool tapRange(int x0, int x1, int width, int dx, int& lo, int& hi)
{
    lo = (x0 > -dx ? x0 : -dx) - x0;
    const int e = width - dx;
    hi = (x1 < e ? x1 : e) - x0;
    return lo < hi;
}

enum { kMaxComponents = 4 * 32 };

// Bytes of the samples of a register block: one vector for AVX2 and AVX-512, two for SSE/NEON
// (measured with GCC 12: one 16-byte vector ran 3x slower than the tap-outer loops for one
// channel, two 64-byte vectors 10x slower).
#if defined(__AVX512F__)
enum { kBlockBytes = 64 };
#else
enum { kBlockBytes = 32 };
#endif

/** The part [b0, b1) of a chunk where every tap is inside the line, as whole register blocks of
`block` samples: the whole-block loops need no per-tap bounds. False when a tap misses the chunk
altogether (a line shorter than the window), or no whole block fits. */
template<typename WT>
bool blockedSpan(const TapRow<WT>& taps, int x0, int x1, int width, int block, int& b0, int& b1)
{
    b0 = 0;
    b1 = x1 - x0;
    for (int t = 0; t < taps.count; t++)
    {
        int lo, hi;
        if (!tapRange(x0, x1, width, taps.dx[t], lo, hi))
            return false;
        b0 = lo > b0 ? lo : b0;
        b1 = hi < b1 ? hi : b1;
    }
    b1 = b0 + (b1 > b0 ? (b1 - b0) / block * block : 0);
    return b1 > b0;
}

// Writes the sums of the block at j0 where the span loops keep theirs: the weight sum, then the P
// weighted sums, in planes of n samples of a.scratch.
template<typename WT, int P, int B>
TRI_INLINE void storeBlock(WT* scratch, int n, int j0, const WT (&sumW)[B], const WT (&acc)[P][B])
{
    for (int j = 0; j < B; j++)
        scratch[j0 + j] = sumW[j];
    for (int p = 0; p < P; p++)
        for (int j = 0; j < B; j++)
            scratch[(size_t)(p + 1) * n + j0 + j] = acc[p][j];
}

// ---- Eqs. 4-5: bilateral smoothing of the gradient field ---------------------------------------
// KC is the compile-time number of components (0: use a.K).

// The samples [s0, s1) of the chunk, tap outer and samples inner, accumulated in a.scratch.
template<typename WT, int KC, bool MASK>
void smoothGradientSpan(const GradientRowArgs<WT>& a, int s0, int s1)
{
    const int K = KC > 0 ? KC : a.K;
    const int n = a.x1 - a.x0;
    WT* sumW = a.scratch;
    WT* acc[KC > 0 ? KC : kMaxComponents];
    const WT* centre[KC > 0 ? KC : kMaxComponents];
    for (int k = 0; k < K; k++)
    {
        acc[k] = a.scratch + (size_t)(k + 1) * n;
        centre[k] = a.grad + (size_t)k * a.total + a.lineStart + a.x0;
    }
    for (int t = 0; t < a.taps.count; t++)
    {
        int lo, hi;
        if (!tapRange(a.x0, a.x1, a.width, a.taps.dx[t], lo, hi))
            continue;
        lo = lo > s0 ? lo : s0;
        hi = hi < s1 ? hi : s1;
        const ptrdiff_t off = a.lineStart + a.taps.delta[t] + a.x0;
        const WT c = a.taps.weight[t];
        const WT* nb[KC > 0 ? KC : kMaxComponents];
        for (int k = 0; k < K; k++)
            nb[k] = a.grad + (size_t)k * a.total + off;
        const WT* m = MASK ? a.valid + off : nullptr;
        // With KC > 0, K is a compile-time constant: the component loops unroll and the sample
        // loop vectorises.
        TRI_IVDEP
        for (int j = lo; j < hi; j++)
        {
            WT d2 = 0;
            for (int k = 0; k < K; k++)
            {
                const WT e = nb[k][j] - centre[k][j];
                d2 += e * e;
            }
            WT w = c * expNeg(d2 * a.negInvTwoSigma2);
            if (MASK)
                w *= m[j];
            sumW[j] += w;
            for (int k = 0; k < K; k++)
                acc[k][j] += w * nb[k][j];
        }
    }
}

// The samples [b0, b1) (whole blocks, every tap inside), one register block at a time with the
// taps inside: the sums stay in registers instead of going through memory at every tap. Each
// sample sees the taps in the same order as in smoothGradientSpan, so the results are the same.
template<typename WT, int KC, bool MASK>
void smoothGradientBlocks(const GradientRowArgs<WT>& a, int b0, int b1)
{
    enum { B = kBlockBytes / (int)sizeof(WT) };
    const int n = a.x1 - a.x0;
    const ptrdiff_t base = a.lineStart + a.x0;
    for (int j0 = b0; j0 < b1; j0 += B)
    {
        WT cen[KC][B], acc[KC][B], sumW[B];
        for (int k = 0; k < KC; k++)
            for (int j = 0; j < B; j++)
            {
                cen[k][j] = a.grad[(size_t)k * a.total + base + j0 + j];
                acc[k][j] = 0;
            }
        for (int j = 0; j < B; j++)
            sumW[j] = 0;
        for (int t = 0; t < a.taps.count; t++)
        {
            const ptrdiff_t off = base + a.taps.delta[t] + j0;
            const WT c = a.taps.weight[t];
            const WT* m = MASK ? a.valid + off : nullptr;
            for (int j = 0; j < B; j++)
            {
                WT nb[KC], d2 = 0;
                for (int k = 0; k < KC; k++)
                {
                    nb[k] = a.grad[(size_t)k * a.total + off + j];
                    const WT e = nb[k] - cen[k][j];
                    d2 += e * e;
                }
                WT w = c * expNeg(d2 * a.negInvTwoSigma2);
                if (MASK)
                    w *= m[j];
                sumW[j] += w;
                for (int k = 0; k < KC; k++)
                    acc[k][j] += w * nb[k];
            }
        }
        storeBlock<WT, KC, B>(a.scratch, n, j0, sumW, acc);
    }
}

template<typename WT, int KC, bool MASK>
void smoothGradientRowT(const GradientRowArgs<WT>& a)
{
    const int K = KC > 0 ? KC : a.K;
    const int n = a.x1 - a.x0;
    for (int j = 0; j < n * (K + 1); j++)
        a.scratch[j] = 0;
    int b0, b1;
    if (KC > 0 && blockedSpan(a.taps, a.x0, a.x1, a.width, kBlockBytes / (int)sizeof(WT), b0, b1))
    {
        smoothGradientSpan<WT, KC, MASK>(a, 0, b0);
        smoothGradientBlocks<WT, (KC > 0 ? KC : 1), MASK>(a, b0, b1);
        smoothGradientSpan<WT, KC, MASK>(a, b1, n);
    }
    else
        smoothGradientSpan<WT, KC, MASK>(a, 0, n);
    const WT* sumW = a.scratch;
    for (int k = 0; k < K; k++)
    {
        WT* o = a.out + (size_t)k * a.total + a.lineStart + a.x0;
        const WT* s = a.scratch + (size_t)(k + 1) * n;
        TRI_IVDEP
        for (int j = 0; j < n; j++)
            o[j] = s[j] / sumW[j];
    }
}

// ---- Eqs. 6-9: detail filter against the tilted plane ------------------------------------------
// CC, DC: compile-time channel count and axis count (0: use a.C, a.D).

// The samples [s0, s1) of the chunk, tap outer and samples inner, accumulated in a.scratch.
template<typename WT, int CC, int DC, bool MASK>
void filterDetailSpan(const DetailRowArgs<WT>& a, int s0, int s1)
{
    const int C = CC > 0 ? CC : a.C;
    const int D = DC > 0 ? DC : a.D;
    const int n = a.x1 - a.x0;
    enum { kC = CC > 0 ? CC : 4, kG = (CC > 0 && DC > 0) ? CC * DC : kMaxComponents,
           kD = DC > 0 ? DC : 32 };
    WT* sumW = a.scratch;
    WT* acc[kC];
    const WT* centre[kC];
    const WT* grad[kG];
    for (int c = 0; c < C; c++)
    {
        acc[c] = a.scratch + (size_t)(c + 1) * n;
        centre[c] = a.src + (size_t)c * a.total + a.lineStart + a.x0;
    }
    for (int k = 0; k < C * D; k++)
        grad[k] = a.grad + (size_t)k * a.total + a.lineStart + a.x0;
    const WT* rad = a.radius + a.lineStart + a.x0;

    for (int t = 0; t < a.taps.count; t++)
    {
        int lo, hi;
        if (!tapRange(a.x0, a.x1, a.width, a.taps.dx[t], lo, hi))
            continue;
        lo = lo > s0 ? lo : s0;
        hi = hi < s1 ? hi : s1;
        const ptrdiff_t off = a.lineStart + a.taps.delta[t] + a.x0;
        const WT cw = a.taps.weight[t];
        const WT ch = a.taps.cheb[t];
        WT z[kD];
        for (int d = 0; d < D; d++)
            z[d] = a.taps.zeta[(size_t)t * D + d];
        const WT* nb[kC];
        for (int c = 0; c < C; c++)
            nb[c] = a.src + (size_t)c * a.total + off;
        const WT* m = MASK ? a.valid + off : nullptr;
        // With CC, DC > 0 the channel and axis loops unroll and the sample loop vectorises.
        TRI_IVDEP
        for (int j = lo; j < hi; j++)
        {
            WT det[kC];
            WT d2 = 0;
            for (int c = 0; c < C; c++)
            {
                WT p = centre[c][j];
                for (int d = 0; d < D; d++)
                    p += grad[c * D + d][j] * z[d];
                det[c] = nb[c][j] - p;
                d2 += det[c] * det[c];
            }
            WT w = cw * expNeg(d2 * a.negInvTwoSigma2);
            w = rad[j] >= ch ? w : (WT)0;
            if (MASK)
                w *= m[j];
            sumW[j] += w;
            for (int c = 0; c < C; c++)
                acc[c][j] += w * det[c];
        }
    }
}

// The samples [b0, b1) (whole blocks, every tap inside), one register block at a time with the
// taps inside, as smoothGradientBlocks; the same results as filterDetailSpan.
template<typename WT, int CC, int DC, bool MASK>
void filterDetailBlocks(const DetailRowArgs<WT>& a, int b0, int b1)
{
    enum { B = kBlockBytes / (int)sizeof(WT) };
    const int n = a.x1 - a.x0;
    const ptrdiff_t base = a.lineStart + a.x0;
    for (int j0 = b0; j0 < b1; j0 += B)
    {
        WT cen[CC][B], grad[CC * DC][B], rad[B], acc[CC][B], sumW[B];
        for (int c = 0; c < CC; c++)
            for (int j = 0; j < B; j++)
            {
                cen[c][j] = a.src[(size_t)c * a.total + base + j0 + j];
                acc[c][j] = 0;
            }
        for (int k = 0; k < CC * DC; k++)
            for (int j = 0; j < B; j++)
                grad[k][j] = a.grad[(size_t)k * a.total + base + j0 + j];
        for (int j = 0; j < B; j++)
        {
            rad[j] = a.radius[base + j0 + j];
            sumW[j] = 0;
        }
        for (int t = 0; t < a.taps.count; t++)
        {
            const ptrdiff_t off = base + a.taps.delta[t] + j0;
            const WT cw = a.taps.weight[t];
            const WT ch = a.taps.cheb[t];
            WT z[DC];
            for (int d = 0; d < DC; d++)
                z[d] = a.taps.zeta[(size_t)t * DC + d];
            const WT* m = MASK ? a.valid + off : nullptr;
            for (int j = 0; j < B; j++)
            {
                WT det[CC];
                WT d2 = 0;
                for (int c = 0; c < CC; c++)
                {
                    WT p = cen[c][j];
                    for (int d = 0; d < DC; d++)
                        p += grad[c * DC + d][j] * z[d];
                    det[c] = a.src[(size_t)c * a.total + off + j] - p;
                    d2 += det[c] * det[c];
                }
                WT w = cw * expNeg(d2 * a.negInvTwoSigma2);
                w = rad[j] >= ch ? w : (WT)0;
                if (MASK)
                    w *= m[j];
                sumW[j] += w;
                for (int c = 0; c < CC; c++)
                    acc[c][j] += w * det[c];
            }
        }
        storeBlock<WT, CC, B>(a.scratch, n, j0, sumW, acc);
    }
}

template<typename WT, int CC, int DC, bool MASK>
void filterDetailRowT(const DetailRowArgs<WT>& a)
{
    const int C = CC > 0 ? CC : a.C;
    const int n = a.x1 - a.x0;
    for (int j = 0; j < n * (C + 1); j++)
        a.scratch[j] = 0;
    int b0, b1;
    if (CC > 0 && DC > 0 && blockedSpan(a.taps, a.x0, a.x1, a.width, kBlockBytes / (int)sizeof(WT), b0, b1))
    {
        filterDetailSpan<WT, CC, DC, MASK>(a, 0, b0);
        filterDetailBlocks<WT, (CC > 0 ? CC : 1), (DC > 0 ? DC : 1), MASK>(a, b0, b1);
        filterDetailSpan<WT, CC, DC, MASK>(a, b1, n);
    }
    else
        filterDetailSpan<WT, CC, DC, MASK>(a, 0, n);
    const WT* sumW = a.scratch;
    for (int c = 0; c < C; c++)
    {
        WT* o = a.out + (size_t)c * a.total + a.lineStart + a.x0;
        const WT* s = a.scratch + (size_t)(c + 1) * n;
        const WT* i0 = a.src + (size_t)c * a.total + a.lineStart + a.x0;
        TRI_IVDEP
        for (int j = 0; j < n; j++)
            o[j] = i0[j] + s[j] / sumW[j];
    }
}

template<typename WT, int KC>
void smoothGradientRowK(const GradientRowArgs<WT>& a)
{
    if (a.valid)
        smoothGradientRowT<WT, KC, true>(a);
    else
        smoothGradientRowT<WT, KC, false>(a);
}

template<typename WT>
void smoothGradientRow(const GradientRowArgs<WT>& a)
{
    switch (a.K)
    {
    case 1:  smoothGradientRowK<WT, 1>(a); break;
    case 2:  smoothGradientRowK<WT, 2>(a); break;
    case 3:  smoothGradientRowK<WT, 3>(a); break;
    case 4:  smoothGradientRowK<WT, 4>(a); break;
    case 6:  smoothGradientRowK<WT, 6>(a); break;
    case 8:  smoothGradientRowK<WT, 8>(a); break;
    case 9:  smoothGradientRowK<WT, 9>(a); break;
    case 12: smoothGradientRowK<WT, 12>(a); break;
    default: smoothGradientRowK<WT, 0>(a); break;
    }
}

template<typename WT, int CC, int DC>
void filterDetailRowCD(const DetailRowArgs<WT>& a)
{
    if (a.valid)
        filterDetailRowT<WT, CC, DC, true>(a);
    else
        filterDetailRowT<WT, CC, DC, false>(a);
}

template<typename WT, int CC>
void filterDetailRowC(const DetailRowArgs<WT>& a)
{
    switch (a.D)
    {
    case 1:  filterDetailRowCD<WT, CC, 1>(a); break;
    case 2:  filterDetailRowCD<WT, CC, 2>(a); break;
    case 3:  filterDetailRowCD<WT, CC, 3>(a); break;
    default: filterDetailRowCD<WT, 0, 0>(a); break;
    }
}

template<typename WT>
void filterDetailRow(const DetailRowArgs<WT>& a)
{
    switch (a.C)
    {
    case 1:  filterDetailRowC<WT, 1>(a); break;
    case 2:  filterDetailRowC<WT, 2>(a); break;
    case 3:  filterDetailRowC<WT, 3>(a); break;
    case 4:  filterDetailRowC<WT, 4>(a); break;
    default: filterDetailRowCD<WT, 0, 0>(a); break;
    }
}

#define TRI_STR2(x) #x
#define TRI_STR(x) TRI_STR2(x)

} // namespace

KernelTable<float> table32f()
{
    KernelTable<float> t = { &smoothGradientRow<float>, &filterDetailRow<float>, TRI_STR(TRILATERAL_ISA), TRILATERAL_ISA_COMPILED != 0 };
    return t;
}

KernelTable<double> table64f()
{
    KernelTable<double> t = { &smoothGradientRow<double>, &filterDetailRow<double>, TRI_STR(TRILATERAL_ISA), TRILATERAL_ISA_COMPILED != 0 };
    return t;
}

} // namespace TRILATERAL_ISA
}}} // namespace cv::trilateral::kernels
