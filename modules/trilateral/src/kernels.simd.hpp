// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The tap loops of the gradient smoothing (Eqs. 4-5, and the fast mode's over cells) and of the
// detail filter (Eqs. 6-9), written once with OpenCV's universal intrinsics and compiled for every
// instruction set the build dispatches to (kernels.dispatch.cpp). All of them run on one loop
// skeleton: register blocks of one vector of samples with the taps inside; in a block whose taps
// leave the line, those taps are loaded lane by lane and the lanes outside get weight 0, so that
// every sample goes through the same operations wherever it lies in its line.

// GCC 12's AVX-512 headers make "undefined" vectors by self-initialisation, which its
// -Wmaybe-uninitialized reports wherever this file inlines them (GCC bug 105593): thousands of
// lines of false warnings per build. Silenced for this file only.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ < 13
#define TRILATERAL_GCC_PR105593 1
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

#include "opencv2/core/hal/intrin.hpp"
#include "kernels.hpp"
#include <cmath>
#include <cstdint>
#include <cstring>

// This file is compiled once per instruction set: its helpers stay in an unnamed namespace inside
// the per-set namespace, and it instantiates no standard-library template, so that the linker
// cannot merge a copy compiled for one instruction set into code that runs on another.

namespace cv {
namespace trilateral {
namespace kernels {
CV_CPU_OPTIMIZATION_NAMESPACE_BEGIN

void smoothGradientRow(const GradientRowArgs<float>& a);
void smoothGradientRow(const GradientRowArgs<double>& a);
void accumulateCellsRow(const CellRowArgs<float>& a);
void accumulateCellsRow(const CellRowArgs<double>& a);
void smoothGradientPairRow(const GradientPairArgs<float>& a);
void smoothGradientPairRow(const GradientPairArgs<double>& a);
void filterDetailRow(const DetailRowArgs<float>& a);
void filterDetailRow(const DetailRowArgs<double>& a);
const char* pathName();

#ifndef CV_CPU_OPTIMIZATION_DECLARATIONS_ONLY

namespace {

enum { kMaxComponents = 4 * 32 };   // C * D: 4 channels, CV_MAX_DIM axes

inline int imin(int a, int b) { return a < b ? a : b; }
inline int imax(int a, int b) { return a > b ? a : b; }

// ---- exp2 of a non-positive argument -----------------------------------------------------------
// The weights are c(zeta) exp(-q) = 2^y with y = log2 c(zeta) - q log2(e): one exponential of a
// sum instead of a product of two. 2^y = 2^n 2^f with n = round(y) put into the exponent bits and
// f in [-1/2, 1/2]; y is clamped so that the result stays a normal number (2^-125 is nothing next
// to the centre tap's weight 1).
// float: 2^f by a degree-4 polynomial fitted for minimax relative error on [-1/2, 1/2], at most
// 2.7e-6 relative in float arithmetic (a weighted mean moves by less than 6e-6 of the spread of
// its inputs; the reference tests allow 2e-5);
// double: the Taylor series of e^(f ln 2) to degree 12, truncation error below 2e-16.
const float kExp2F[5] = {9.9999926143e-01f, 6.9312181452e-01f, 2.4024744850e-01f,
                         5.5917862104e-02f, 9.5701016527e-03f};

inline double exp2Coeff(int k)
{
    double c = 1;
    for (int i = 1; i <= k; i++)
        c *= 0.69314718055994530942 / i;
    return c;
}

//! Scalar operations, for builds without vectors of WT (then the only path).
template<typename T>
struct ScalarOps
{
    typedef T V;
    enum { lanes = 1 };
    static inline V load(const T* p) { return *p; }
    static inline void store(T* p, V v) { *p = v; }
    static inline V all(T v) { return v; }
    static inline V zero() { return 0; }
    static inline V fma(V a, V b, V c) { return a * b + c; }
    static inline V selectGE(V a, V b, V x) { return a >= b ? x : (T)0; }
    static inline V max(V a, V b) { return a > b ? a : b; }
    static inline V sqrt(V a) { return std::sqrt(a); }
    static inline V exp2(V y);
};

template<>
inline float ScalarOps<float>::exp2(float y)
{
    y = y < -125.0f ? -125.0f : y;
    const float n = std::nearbyint(y);
    const float f = y - n;
    float p = kExp2F[4];
    for (int k = 3; k >= 0; k--)
        p = p * f + kExp2F[k];
    int32_t pb;
    std::memcpy(&pb, &p, sizeof(pb));
    pb += (int32_t)n * (1 << 23);
    std::memcpy(&p, &pb, sizeof(p));
    return p;
}

template<>
inline double ScalarOps<double>::exp2(double y)
{
    y = y < -1020.0 ? -1020.0 : y;
    const double n = std::nearbyint(y);
    const double f = y - n;
    double p = exp2Coeff(12);
    for (int k = 11; k >= 0; k--)
        p = p * f + exp2Coeff(k);
    int64_t pb;
    std::memcpy(&pb, &p, sizeof(pb));
    pb += (int64_t)n * ((int64_t)1 << 52);
    std::memcpy(&p, &pb, sizeof(p));
    return p;
}

#if CV_SIMD
struct VecOps32
{
    typedef float T;
    typedef v_float32 V;
    enum { lanes = v_float32::nlanes };
    static inline V load(const float* p) { return vx_load(p); }
    static inline void store(float* p, const V& v) { v_store(p, v); }
    static inline V all(float v) { return vx_setall_f32(v); }
    static inline V zero() { return vx_setzero_f32(); }
    static inline V fma(const V& a, const V& b, const V& c) { return v_fma(a, b, c); }
    static inline V selectGE(const V& a, const V& b, const V& x) { return v_select(a >= b, x, zero()); }
    static inline V max(const V& a, const V& b) { return v_max(a, b); }
    static inline V sqrt(const V& a) { return v_sqrt(a); }
    static CV_ALWAYS_INLINE V exp2(V y)
    {
        y = v_max(y, all(-125.0f));
        const v_int32 n = v_round(y);
        const V f = y - v_cvt_f32(n);
        V p = fma(all(kExp2F[4]), f, all(kExp2F[3]));
        p = fma(p, f, all(kExp2F[2]));
        p = fma(p, f, all(kExp2F[1]));
        p = fma(p, f, all(kExp2F[0]));
        return v_reinterpret_as_f32(v_reinterpret_as_s32(p) + v_shl<23>(n));
    }
};
typedef VecOps32 Ops32;
#else
typedef ScalarOps<float> Ops32;
#endif

#if CV_SIMD_64F
struct VecOps64
{
    typedef double T;
    typedef v_float64 V;
    enum { lanes = v_float64::nlanes };
    static inline V load(const double* p) { return vx_load(p); }
    static inline void store(double* p, const V& v) { v_store(p, v); }
    static inline V all(double v) { return vx_setall_f64(v); }
    static inline V zero() { return vx_setzero_f64(); }
    static inline V fma(const V& a, const V& b, const V& c) { return v_fma(a, b, c); }
    static inline V selectGE(const V& a, const V& b, const V& x) { return v_select(a >= b, x, zero()); }
    static inline V max(const V& a, const V& b) { return v_max(a, b); }
    static inline V sqrt(const V& a) { return v_sqrt(a); }
    static CV_ALWAYS_INLINE V exp2(V y)
    {
        // Rounding by adding and subtracting 1.5 * 2^52 leaves n in the low bits of the sum.
        const V magic = all(6755399441055744.0);
        y = v_max(y, all(-1020.0));
        const V t = y + magic;
        const V f = y - (t - magic);
        V p = all(exp2Coeff(12));
        for (int k = 11; k >= 0; k--)
            p = fma(p, f, all(exp2Coeff(k)));
        return v_reinterpret_as_f64(v_reinterpret_as_s64(p) + v_shl<52>(v_reinterpret_as_s64(t)));
    }
};
typedef VecOps64 Ops64;
#else
typedef ScalarOps<double> Ops64;
#endif

// ---- lanes of the blocks that touch the ends of a line ----------------------------------------

//! Loads taps that are inside the line for every lane.
template<class O>
struct WholeLoad
{
    inline typename O::V operator()(const typename O::T* p) const { return O::load(p); }
};

//! Loads lanes [lo, hi) of p, 0 in the others, reading p[lo..hi) only.
template<class O>
struct PartialLoad
{
    int lo, hi;
    inline typename O::V operator()(const typename O::T* p) const
    {
        typename O::T buf[O::lanes];
        for (int i = 0; i < O::lanes; i++)
            buf[i] = i >= lo && i < hi ? p[i] : (typename O::T)0;
        return O::load(buf);
    }
};

//! 1 in lanes [lo, hi), 0 in the others.
template<class O>
inline typename O::V laneMask(int lo, int hi)
{
    typename O::T buf[O::lanes];
    for (int i = 0; i < O::lanes; i++)
        buf[i] = i >= lo && i < hi ? (typename O::T)1 : (typename O::T)0;
    return O::load(buf);
}

//! Stores the first m lanes of v at p.
template<class O>
inline void storeLanes(typename O::T* p, const typename O::V& v, int m)
{
    if (m == O::lanes)
    {
        O::store(p, v);
        return;
    }
    typename O::T buf[O::lanes];
    O::store(buf, v);
    for (int i = 0; i < m; i++)
        p[i] = buf[i];
}

// ---- the loop skeleton --------------------------------------------------------------------------
// A stage S holds the sums of one block of samples (a local object: the compiler keeps its sums
// in registers) and provides
//   begin(base, xs, m, ld)   the centre values: lanes [0, m) from element index base, at x = xs,
//   tapEnd(), selectFrom()   the block's taps are [0, tapEnd()); from selectFrom() on, the weight
//                            is also gated per lane (the detail filter's region test),
//   tap<SELECT, KEEP>(t, off, ld, keep)   adds tap t, whose neighbour of lane 0 is element off,
//                            read through ld; with KEEP the weight is multiplied by keep (0 in
//                            lanes whose neighbour is missing or outside the line),
//   finish(base, m)          writes the block's results.
// The stages copy what their loops read out of the argument structures: the vector stores of the
// pair stage may alias anything, and would otherwise force a reload at every tap.

template<class O, class S, bool MASK, bool SELECT, bool EDGE>
CV_ALWAYS_INLINE void tapRange(S& s, const TapRow<typename O::T>& taps, const typename O::T* valid, ptrdiff_t base,
                     int xs, int width, int m, int t0, int t1)
{
    const ptrdiff_t* delta = taps.delta;
    const int* dxs = taps.dx;
    for (int t = t0; t < t1; t++)
    {
        const ptrdiff_t off = base + delta[t];
        if (EDGE)
        {
            // Lanes whose neighbour x + dx lies inside the line.
            const int dx = dxs[t];
            const int lo = imax(0, -dx - xs), hi = imin(m, width - dx - xs);
            if (lo >= hi)
                continue;
            if (lo > 0 || hi < O::lanes)
            {
                const PartialLoad<O> ld = {lo, hi};
                s.template tap<SELECT, true>(t, off, ld, MASK ? ld(valid + off) : laneMask<O>(lo, hi));
                continue;
            }
        }
        const WholeLoad<O> ld;
        if (MASK)
            s.template tap<SELECT, true>(t, off, ld, ld(valid + off));
        else
            s.template tap<SELECT, false>(t, off, ld, O::zero());   // keep unused
    }
}

template<class O, class S, bool MASK, bool EDGE, class Args>
CV_ALWAYS_INLINE void runBlock(const Args& a, ptrdiff_t base, int xs, int m)
{
    S s(a);
    if (EDGE && m < O::lanes)
        s.begin(base, xs, m, PartialLoad<O>{0, m});
    else
        s.begin(base, xs, m, WholeLoad<O>());
    const int end = s.tapEnd(), sel = imin(s.selectFrom(), end);
    tapRange<O, S, MASK, false, EDGE>(s, a.taps, a.valid, base, xs, a.width, m, 0, sel);
    tapRange<O, S, MASK, true, EDGE>(s, a.taps, a.valid, base, xs, a.width, m, sel, end);
    s.finish(base, m);
}

//! Runs stage S over the chunk [x0, x1) of a line: whole vectors of samples whose taps all stay
//! inside the line the fast way, the others (near the ends, and a last partial vector) lane-wise.
template<class O, class S, bool MASK, class Args>
void runChunk(const Args& a)
{
    const int n = a.x1 - a.x0;
    int dxMin = 0, dxMax = 0;
    for (int t = 0; t < a.taps.count; t++)
    {
        dxMin = imin(dxMin, a.taps.dx[t]);
        dxMax = imax(dxMax, a.taps.dx[t]);
    }
    // The samples j of the chunk with 0 <= x0 + j + dx < width for every tap.
    const int b0 = imax(0, -dxMin - a.x0), b1 = imin(n, a.width - dxMax - a.x0);
    for (int j = 0; j < n; j += O::lanes)
    {
        const ptrdiff_t base = a.lineStart + a.x0 + j;
        if (j >= b0 && j + O::lanes <= b1)
            runBlock<O, S, MASK, false>(a, base, a.x0 + j, O::lanes);
        else
            runBlock<O, S, MASK, true>(a, base, a.x0 + j, imin(O::lanes, n - j));
    }
}

// ---- Eqs. 4-5: bilateral smoothing of the gradient field ---------------------------------------
// KC: compile-time number of components K = C D (0: at run time).

template<class O, int KC>
struct GradientStage
{
    typedef typename O::T T;
    typedef typename O::V V;
    enum { KMAX = KC > 0 ? KC : kMaxComponents };

    const int K, count;
    const T* grad;
    T* out;
    const size_t total;
    const T* logWeight;
    const V scale;
    V cen[KMAX], acc[KMAX], sum;

    explicit GradientStage(const GradientRowArgs<T>& a)
        : K(KC > 0 ? KC : a.K), count(a.taps.count), grad(a.grad), out(a.out), total(a.total),
          logWeight(a.taps.logWeight), scale(O::all(a.rangeScale)) {}

    template<class L>
    CV_ALWAYS_INLINE void begin(ptrdiff_t base, int, int, const L& ld)
    {
        for (int k = 0; k < K; k++)
        {
            cen[k] = ld(grad + (size_t)k * total + base);
            acc[k] = O::zero();
        }
        sum = O::zero();
    }
    inline int tapEnd() const { return count; }
    inline int selectFrom() const { return count; }

    template<bool SELECT, bool KEEP, class L>
    CV_ALWAYS_INLINE void tap(int t, ptrdiff_t off, const L& ld, const V& keep)
    {
        // The neighbours are read twice (from L1) rather than kept through the exponential:
        // K of them live at once would push the sums out of the registers.
        V d2 = O::zero();
        for (int k = 0; k < K; k++)
        {
            const V e = ld(grad + (size_t)k * total + off) - cen[k];
            d2 = O::fma(e, e, d2);
        }
        V w = O::exp2(O::fma(d2, scale, O::all(logWeight[t])));
        if (KEEP)
            w = w * keep;
        sum = sum + w;
        for (int k = 0; k < K; k++)
            acc[k] = O::fma(w, ld(grad + (size_t)k * total + off), acc[k]);
    }

    CV_ALWAYS_INLINE void finish(ptrdiff_t base, int m)
    {
        for (int k = 0; k < K; k++)
            storeLanes<O>(out + (size_t)k * total + base, acc[k] / sum, m);
    }
};

template<class O, int KC>
void smoothGradientRowK(const GradientRowArgs<typename O::T>& a)
{
    if (a.valid)
        runChunk<O, GradientStage<O, KC>, true>(a);
    else
        runChunk<O, GradientStage<O, KC>, false>(a);
}

template<class O>
void smoothGradientRowT(const GradientRowArgs<typename O::T>& a)
{
    // 2-D signals go to the pair stage: here K = C D for 1-D and 3-D, the rest at run time.
    switch (a.K)
    {
    case 1:  smoothGradientRowK<O, 1>(a); break;
    case 2:  smoothGradientRowK<O, 2>(a); break;
    case 3:  smoothGradientRowK<O, 3>(a); break;
    case 4:  smoothGradientRowK<O, 4>(a); break;
    case 6:  smoothGradientRowK<O, 6>(a); break;
    case 9:  smoothGradientRowK<O, 9>(a); break;
    case 12: smoothGradientRowK<O, 12>(a); break;
    default: smoothGradientRowK<O, 0>(a); break;
    }
}

// ---- the fast mode's gradient smoothing: the cells of one ring --------------------------------
// The terms of CellRowArgs added to the running sums, which a block loads in begin() and stores
// back in finish(): the rings come one call after another.

template<class O, int KC, bool MOMENTS>
struct CellStage
{
    typedef typename O::T T;
    typedef typename O::V V;
    enum { KMAX = KC > 0 ? KC : kMaxComponents };

    const int K, count;
    const T* grad;
    const T* field;
    const T* m2;
    T* sums;
    const size_t total;
    const T* logWeight;
    const T S2;
    const V scale;             // -log2(e) / 2 ...
    const V invS2, invK, vS2;  // ... and the factors of the moments
    V cen[KMAX], acc[KMAX], sum;

    explicit CellStage(const CellRowArgs<T>& a)
        : K(KC > 0 ? KC : a.K), count(a.taps.count), grad(a.grad), field(a.field), m2(a.m2), sums(a.sums),
          total(a.total), logWeight(a.taps.logWeight), S2(a.S2), scale(O::all((T)-0.72134752044448170368)),
          invS2(O::all((T)1 / a.S2)), invK(O::all((T)1 / (T)(KC > 0 ? KC : a.K))), vS2(O::all(a.S2)) {}

    template<class L>
    CV_ALWAYS_INLINE void begin(ptrdiff_t base, int, int, const L& ld)
    {
        for (int k = 0; k < K; k++)
        {
            cen[k] = ld(grad + (size_t)k * total + base);
            acc[k] = ld(sums + (size_t)(k + 1) * total + base);
        }
        sum = ld(sums + base);
    }
    inline int tapEnd() const { return count; }
    inline int selectFrom() const { return count; }

    template<bool SELECT, bool KEEP, class L>
    CV_ALWAYS_INLINE void tap(int t, ptrdiff_t off, const L& ld, const V& keep)
    {
        V d2 = O::zero(), mm = O::zero();
        for (int k = 0; k < K; k++)
        {
            const V mu = ld(field + (size_t)k * total + off);
            const V e = mu - cen[k];
            d2 = O::fma(e, e, d2);
            if (MOMENTS)
                mm = O::fma(mu, mu, mm);
        }
        V w;
        if (MOMENTS)
        {
            const V tau2 = O::max(ld(m2 + off) - mm, O::zero()) * invK;
            const V inv = O::all((T)1) / (vS2 + tau2);
            const V f = vS2 * inv;
            V pw = O::all((T)1);
            for (int k = 1; k < K; k += 2)
                pw = pw * f;
            if (K % 2)
                pw = pw * O::sqrt(f);
            w = pw * O::exp2(O::fma(d2 * inv, scale, O::all(logWeight[t])));
            if (KEEP)
                w = w * keep;
            sum = sum + w;
            // w (f mu + (1 - f) g) = w g + w f (mu - g)
            const V wf = w * f;
            for (int k = 0; k < K; k++)
                acc[k] = O::fma(wf, ld(field + (size_t)k * total + off) - cen[k], O::fma(w, cen[k], acc[k]));
        }
        else
        {
            w = O::exp2(O::fma(d2 * invS2, scale, O::all(logWeight[t])));
            if (KEEP)
                w = w * keep;
            sum = sum + w;
            for (int k = 0; k < K; k++)
                acc[k] = O::fma(w, ld(field + (size_t)k * total + off), acc[k]);
        }
    }

    CV_ALWAYS_INLINE void finish(ptrdiff_t base, int m)
    {
        storeLanes<O>(sums + base, sum, m);
        for (int k = 0; k < K; k++)
            storeLanes<O>(sums + (size_t)(k + 1) * total + base, acc[k], m);
    }
};

template<class O, int KC>
void accumulateCellsRowK(const CellRowArgs<typename O::T>& a)
{
    if (a.m2)
    {
        if (a.valid)
            runChunk<O, CellStage<O, KC, true>, true>(a);
        else
            runChunk<O, CellStage<O, KC, true>, false>(a);
    }
    else if (a.valid)
        runChunk<O, CellStage<O, KC, false>, true>(a);
    else
        runChunk<O, CellStage<O, KC, false>, false>(a);
}

template<class O>
void accumulateCellsRowT(const CellRowArgs<typename O::T>& a)
{
    switch (a.K)
    {
    case 1:  accumulateCellsRowK<O, 1>(a); break;
    case 2:  accumulateCellsRowK<O, 2>(a); break;
    case 3:  accumulateCellsRowK<O, 3>(a); break;
    case 4:  accumulateCellsRowK<O, 4>(a); break;
    case 6:  accumulateCellsRowK<O, 6>(a); break;
    case 8:  accumulateCellsRowK<O, 8>(a); break;
    default: accumulateCellsRowK<O, 0>(a); break;
    }
}

// ---- Eqs. 4-5 on a 2-D signal, over pairs -------------------------------------------------------
// The weight of Eqs. 4-5 is symmetric, w(x, x + zeta) = w(x + zeta, x). Over the half window (zeta
// below, or to the right on the same line) each pair's weight is computed once and serves both
// samples: x adds it in registers, x + zeta in the partner sums of its line, which the caller
// keeps until the line is complete (GradientPairArgs). A line's result is its own sums plus its
// partner sums. OWN = false: a line above the caller's band, which only gives to the lines below.
// Both sides sum w e with e = g(x) - g(x + zeta), the difference the weight is made of: it stays
// in registers (the stage is bound by loads and stores, not by arithmetic), the partner adds it as
// its neighbour minus its own value, x as the negative of that.

template<class O, int KC, bool OWN, bool MASK>
struct GradientPairStage
{
    typedef typename O::T T;
    typedef typename O::V V;
    enum { K = KC };

    const T* grad;
    T* out;
    const T* valid;
    const size_t total, outTotal;
    const T* logWeight;
    T* const* tapPartner;
    const T* ownPartner;
    const size_t stride;
    const int count;
    const V scale;
    V cen[K], acc[K], sum, vcen;
    int xs;

    explicit GradientPairStage(const GradientPairArgs<T>& a)
        : grad(a.grad), out(a.out), valid(a.valid), total(a.total), outTotal(a.outTotal), logWeight(a.taps.logWeight),
          tapPartner(a.tapPartner), ownPartner(a.partner[0]), stride((size_t)a.partnerStride),
          count(a.taps.count), scale(O::all(a.rangeScale)) {}

    template<class L>
    CV_ALWAYS_INLINE void begin(ptrdiff_t base, int x, int, const L& ld)
    {
        xs = x;
        // The centre tap: weight valid(x), difference 0.
        vcen = MASK ? ld(valid + base) : O::all(1);
        for (int k = 0; k < K; k++)
        {
            cen[k] = ld(grad + (size_t)k * total + base);
            acc[k] = O::zero();
        }
        sum = vcen;
    }
    inline int tapEnd() const { return count; }
    inline int selectFrom() const { return count; }

    template<bool SELECT, bool KEEP, class L>
    CV_ALWAYS_INLINE void tap(int t, ptrdiff_t off, const L& ld, const V& keep)
    {
        V e[K];
        V d2 = O::zero();
        for (int k = 0; k < K; k++)
        {
            e[k] = cen[k] - ld(grad + (size_t)k * total + off);
            d2 = O::fma(e[k], e[k], d2);
        }
        V w = O::exp2(O::fma(d2, scale, O::all(logWeight[t])));
        if (KEEP)
            w = w * keep;
        if (MASK)
            w = w * vcen;            // a missing x gives nothing to its partner either
        if (OWN)
        {
            sum = sum + w;
            for (int k = 0; k < K; k++)
                acc[k] = O::fma(w, e[k], acc[k]);
        }
        // The partner's sums; their rows are padded, so the lanes outside the line (weight 0)
        // stay inside the rows.
        T* p = tapPartner[t] + xs;
        O::store(p, O::load(p) + w);
        for (int k = 0; k < K; k++)
        {
            T* q = p + (k + 1) * stride;
            O::store(q, O::fma(w, e[k], O::load(q)));
        }
    }

    CV_ALWAYS_INLINE void finish(ptrdiff_t, int m)
    {
        if (!OWN)
            return;
        const T* p = ownPartner + xs;
        const V total_ = sum + O::load(p);
        for (int k = 0; k < K; k++)
            storeLanes<O>(out + (size_t)k * outTotal + xs,
                          cen[k] + (O::load(p + (k + 1) * stride) - acc[k]) / total_, m);
    }
};

template<class O, int KC>
void smoothGradientPairRowK(const GradientPairArgs<typename O::T>& a)
{
    if (a.out)
    {
        if (a.valid)
            runChunk<O, GradientPairStage<O, KC, true, true>, true>(a);
        else
            runChunk<O, GradientPairStage<O, KC, true, false>, false>(a);
    }
    else
    {
        if (a.valid)
            runChunk<O, GradientPairStage<O, KC, false, true>, true>(a);
        else
            runChunk<O, GradientPairStage<O, KC, false, false>, false>(a);
    }
}

template<class O>
void smoothGradientPairRowT(const GradientPairArgs<typename O::T>& a)
{
    switch (a.K)   // K = 2 C, C = 1 to 4
    {
    case 2:  smoothGradientPairRowK<O, 2>(a); break;
    case 4:  smoothGradientPairRowK<O, 4>(a); break;
    case 6:  smoothGradientPairRowK<O, 6>(a); break;
    default: smoothGradientPairRowK<O, 8>(a); break;
    }
}

// ---- Eqs. 6-9: detail filter against the tilted plane ------------------------------------------
// CC, DC: compile-time channel and axis counts (DC = 0: at run time).

template<class O, int CC, int DC>
struct DetailStage
{
    typedef typename O::T T;
    typedef typename O::V V;
    enum { C = CC, DMAX = DC > 0 ? DC : 32, GMAX = CC * DMAX };

    const int D;
    const T* src;
    const T* grad;
    const T* radius;
    T* out;
    const size_t total;
    const T* logWeight;
    const T* cheb;
    const T* zeta;
    const TapRow<T>& taps;
    const V scale;
    V cen[C], g[GMAX], acc[C], rad, sum;
    int end, sel;

    explicit DetailStage(const DetailRowArgs<T>& a)
        : D(DC > 0 ? DC : a.D), src(a.src), grad(a.grad), radius(a.radius), out(a.out), total(a.total),
          logWeight(a.taps.logWeight), cheb(a.taps.cheb), zeta(a.taps.zeta), taps(a.taps),
          scale(O::all(a.rangeScale)) {}

    template<class L>
    CV_ALWAYS_INLINE void begin(ptrdiff_t base, int, int m, const L& ld)
    {
        for (int c = 0; c < C; c++)
        {
            cen[c] = ld(src + (size_t)c * total + base);
            acc[c] = O::zero();
        }
        for (int k = 0; k < C * D; k++)
            g[k] = ld(grad + (size_t)k * total + base);
        rad = ld(radius + base);
        sum = O::zero();
        // The taps are sorted by Chebyshev norm: those beyond the block's largest region weigh 0
        // in every lane, those within its smallest need no test.
        int hmin = taps.maxRadius, hmax = -1;
        for (int i = 0; i < m; i++)
        {
            const int h = (int)radius[base + i];
            hmin = imin(hmin, h);
            hmax = imax(hmax, h);
        }
        end = hmax < 0 ? 0 : imin(taps.count, taps.endForRadius[imin(hmax, taps.maxRadius)]);
        sel = hmin < 0 ? 0 : imin(taps.count, taps.endForRadius[imin(hmin, taps.maxRadius)]);
    }
    CV_ALWAYS_INLINE int tapEnd() const { return end; }
    CV_ALWAYS_INLINE int selectFrom() const { return sel; }

    template<bool SELECT, bool KEEP, class L>
    CV_ALWAYS_INLINE void tap(int t, ptrdiff_t off, const L& ld, const V& keep)
    {
        V z[DMAX];
        for (int d = 0; d < D; d++)
            z[d] = O::all(zeta[(size_t)t * D + d]);
        V det[C];
        V d2 = O::zero();
        for (int c = 0; c < C; c++)
        {
            V p = cen[c];
            for (int d = 0; d < D; d++)
                p = O::fma(g[c * D + d], z[d], p);
            det[c] = ld(src + (size_t)c * total + off) - p;
            d2 = O::fma(det[c], det[c], d2);
        }
        V w = O::exp2(O::fma(d2, scale, O::all(logWeight[t])));
        if (SELECT)
            w = O::selectGE(rad, O::all(cheb[t]), w);
        if (KEEP)
            w = w * keep;
        sum = sum + w;
        for (int c = 0; c < C; c++)
            acc[c] = O::fma(w, det[c], acc[c]);
    }

    CV_ALWAYS_INLINE void finish(ptrdiff_t base, int m)
    {
        for (int c = 0; c < C; c++)
            storeLanes<O>(out + (size_t)c * total + base, cen[c] + acc[c] / sum, m);
    }
};

template<class O, int CC, int DC>
void filterDetailRowCD(const DetailRowArgs<typename O::T>& a)
{
    if (a.valid)
        runChunk<O, DetailStage<O, CC, DC>, true>(a);
    else
        runChunk<O, DetailStage<O, CC, DC>, false>(a);
}

template<class O, int CC>
void filterDetailRowC(const DetailRowArgs<typename O::T>& a)
{
    switch (a.D)
    {
    case 1:  filterDetailRowCD<O, CC, 1>(a); break;
    case 2:  filterDetailRowCD<O, CC, 2>(a); break;
    case 3:  filterDetailRowCD<O, CC, 3>(a); break;
    default: filterDetailRowCD<O, CC, 0>(a); break;
    }
}

template<class O>
void filterDetailRowT(const DetailRowArgs<typename O::T>& a)
{
    switch (a.C)
    {
    case 1:  filterDetailRowC<O, 1>(a); break;
    case 2:  filterDetailRowC<O, 2>(a); break;
    case 3:  filterDetailRowC<O, 3>(a); break;
    default: filterDetailRowC<O, 4>(a); break;   // C is 1 to 4
    }
}

} // namespace

void smoothGradientRow(const GradientRowArgs<float>& a) { smoothGradientRowT<Ops32>(a); }
void smoothGradientRow(const GradientRowArgs<double>& a) { smoothGradientRowT<Ops64>(a); }
void accumulateCellsRow(const CellRowArgs<float>& a) { accumulateCellsRowT<Ops32>(a); }
void accumulateCellsRow(const CellRowArgs<double>& a) { accumulateCellsRowT<Ops64>(a); }
void smoothGradientPairRow(const GradientPairArgs<float>& a) { smoothGradientPairRowT<Ops32>(a); }
void smoothGradientPairRow(const GradientPairArgs<double>& a) { smoothGradientPairRowT<Ops64>(a); }
void filterDetailRow(const DetailRowArgs<float>& a) { filterDetailRowT<Ops32>(a); }
void filterDetailRow(const DetailRowArgs<double>& a) { filterDetailRowT<Ops64>(a); }

const char* pathName()
{
#ifdef CV_CPU_DISPATCH_MODE
    return CVAUX_STR(CV_CPU_DISPATCH_MODE);
#else
    return "BASELINE";
#endif
}

#endif // CV_CPU_OPTIMIZATION_DECLARATIONS_ONLY

CV_CPU_OPTIMIZATION_NAMESPACE_END
}}} // namespace cv::trilateral::kernels

#ifdef TRILATERAL_GCC_PR105593
#pragma GCC diagnostic pop
#undef TRILATERAL_GCC_PR105593
#endif
