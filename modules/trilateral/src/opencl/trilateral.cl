// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// OpenCL kernels of the trilateral filter on 2-D images (ocl_filter.cpp): the stages of the CPU
// path on planar float buffers, plane p of a field at [p * n, (p + 1) * n), n = rows * cols. The
// taps come from the host in the CPU path's order, and every sum is taken in the CPU path's
// order with the same fused multiply-adds and the same exp2() polynomial (kernels.simd.hpp), so
// that the two agree to rounding.
//
// Build options: -D C=<channels> -D K=<2 C> (gradient components: d/dx, d/dy per channel).

#pragma OPENCL FP_CONTRACT OFF

// The three weighted averages process 8 neighbouring samples per work-item in vectors: a CPU
// device (PoCL) does not vectorise across work-items around a loop over taps, and a GPU loses
// nothing.
// The loops over channels and components are unrolled (#pragma unroll) so that their arrays
// live in registers: PoCL leaves them on the stack otherwise.
#define VW 8
typedef float8 floatV;
typedef int8 intV;

// 2^y for y <= 0, the weight c(zeta) exp(-q) of a tap as one exponential of
// y = log2 c(zeta) - q log2(e): 2^round(y) put into the exponent bits times a degree-4 minimax
// polynomial of the rest (the CPU kernels' coefficients). Rounding by adding 1.5 * 2^23 leaves
// round(y) in the low mantissa bits of the sum, whose shift by 23 is then round(y) << 23 (PoCL
// has no instruction for rint()).
inline floatV exp2V(floatV y)
{
    y = select(y, (floatV)(-125.0f), y < -125.0f);
    const floatV magic = (floatV)(12582912.0f);
    const floatV t = y + magic;
    const floatV f = y - (t - magic);
    floatV p = fma((floatV)(9.5701016527e-03f), f, (floatV)(5.5917862104e-02f));
    p = fma(p, f, (floatV)(2.4024744850e-01f));
    p = fma(p, f, (floatV)(6.9312181452e-01f));
    p = fma(p, f, (floatV)(9.9999926143e-01f));
    return as_float8(as_int8(p) + (as_int8(t) << 23));
}

// The 8 values of row `row` (element index of its x = 0) at x = xx0 .. xx0 + 7 of a plane; 0
// where x is outside the image, so that the sample's validity (also 0 there) cancels the term.
// `inside`: all 8 are inside (the caller tests it once per tap).
inline floatV loadV(__global const float* plane, int row, int xx0, int W, bool inside)
{
    if (inside)
        return vload8(0, plane + row + xx0);
    float t[VW];
    for (int l = 0; l < VW; l++)
        t[l] = xx0 + l >= 0 && xx0 + l < W ? plane[row + xx0 + l] : 0.0f;
    return vload8(0, t);
}

inline bool insideV(int xx0, int W)
{
    return xx0 >= 0 && xx0 + VW <= W;
}

// Stores the lanes of v that lie inside the row (x < W).
#define STORE_LANES(NAME, T, TV) \
    inline void NAME(TV v, __global T* plane, int row, int x0, int W) \
    { \
        if (x0 + VW <= W) \
        { \
            vstore8(v, 0, plane + row + x0); \
            return; \
        } \
        T t[VW]; \
        vstore8(v, 0, t); \
        for (int l = 0; l < VW && x0 + l < W; l++) \
            plane[row + x0 + l] = t[l]; \
    }

STORE_LANES(storeV, float, floatV)

// Interleaved CV_32FC(C) -> C planes; non-finite samples (any channel) become 0 with valid 0.
__kernel void prepare(__global const float* src, __global float* I, __global float* valid, int W, int H)
{
    const int x = get_global_id(0), y = get_global_id(1);
    if (x >= W || y >= H)
        return;
    const int n = W * H, i = y * W + x;
    bool ok = true;
    #pragma unroll
    for (int c = 0; c < C; c++)
        ok = ok && isfinite(src[i * C + c]);
    #pragma unroll
    for (int c = 0; c < C; c++)
        I[c * n + i] = ok ? src[i * C + c] : 0.0f;
    valid[i] = ok ? 1.0f : 0.0f;
}

// Forward differences, the backward one at the last sample; 0 where both are missing.
__kernel void gradient(__global const float* I, __global const float* valid, __global float* g, int W, int H)
{
    const int x = get_global_id(0), y = get_global_id(1);
    if (x >= W || y >= H)
        return;
    const int n = W * H, i = y * W + x;
    const bool self = valid[i] != 0.0f;
    const bool fx = x + 1 < W && valid[i + 1] != 0.0f, bx = x > 0 && valid[i - 1] != 0.0f;
    const bool fy = y + 1 < H && valid[i + W] != 0.0f, by = y > 0 && valid[i - W] != 0.0f;
    #pragma unroll
    for (int c = 0; c < C; c++)
    {
        __global const float* p = I + c * n;
        float dx = 0.0f, dy = 0.0f;
        if (self)
        {
            dx = fx ? p[i + 1] - p[i] : bx ? p[i] - p[i - 1] : 0.0f;
            dy = fy ? p[i + W] - p[i] : by ? p[i] - p[i - W] : 0.0f;
        }
        g[(c * 2) * n + i] = dx;
        g[(c * 2 + 1) * n + i] = dy;
    }
}

// The gradient of samples x0 .. x0 + 7 of a row and their running sums of Eqs. 4-5 (sum of
// weights, then the K weighted components), which the tap kernels add to ring by ring.
inline void loadSums(__global const float* g, __global const float* sums, int n, int row, int x0, int W,
                     floatV* cen, floatV* acc, floatV* sumW)
{
    const bool self = insideV(x0, W);
    #pragma unroll
    for (int k = 0; k < K; k++)
    {
        cen[k] = loadV(g + k * n, row, x0, W, self);
        acc[k] = loadV(sums + (k + 1) * n, row, x0, W, self);
    }
    *sumW = loadV(sums, row, x0, W, self);
}

inline void storeSums(__global float* sums, int n, int row, int x0, int W, const floatV* acc, floatV sumW)
{
    storeV(sumW, sums, row, x0, W);
    #pragma unroll
    for (int k = 0; k < K; k++)
        storeV(acc[k], sums + (k + 1) * n, row, x0, W);
}

// Eqs. 4-5 over the taps [t0, t0 + count): the weights and weighted gradients added to `sums`
// (K + 1 planes: sum of weights, then the K weighted components). The weight is
// 2^((d2 dscale) scale + log2 c): the exact filter's with dscale = 1 (d2 * 1 = d2), the fast
// mode's single-offset cells with dscale = 1 / S2 and scale = -log2(e) / 2, each as the CPU path
// rounds it. MASKED: some samples are missing (valid 0). Work-item (bx, y) takes the samples
// x = 8 bx .. 8 bx + 7.
__kernel void smooth_taps(__global const float* g, __global const float* valid, __global float* sums,
                          __global const int* tdx, __global const int* tdy, __global const float* logW,
                          int t0, int count, int W, int H, float scale, float dscale, int masked)
{
    const int x0 = get_global_id(0) * VW, y = get_global_id(1);
    if (x0 >= W || y >= H)
        return;
    const int n = W * H, row = y * W;
    floatV cen[K], acc[K], sumW;
    loadSums(g, sums, n, row, x0, W, cen, acc, &sumW);
    for (int t = t0; t < t0 + count; t++)
    {
        const int yy = y + tdy[t];
        if (yy < 0 || yy >= H)
            continue;
        const int nrow = yy * W, xx0 = x0 + tdx[t];
        const bool in = insideV(xx0, W);
        // The neighbour's gradient is loaded twice (from cache) rather than kept: with several
        // channels K more live vectors spill the registers of a CPU device.
        floatV d2 = (floatV)(0.0f);
        #pragma unroll
        for (int k = 0; k < K; k++)
        {
            const floatV e = loadV(g + k * n, nrow, xx0, W, in) - cen[k];
            d2 = fma(e, e, d2);
        }
        floatV w = exp2V(fma(d2 * dscale, (floatV)(scale), (floatV)(logW[t])));
        if (masked || !in)
            w *= loadV(valid, nrow, xx0, W, in);
        sumW += w;
        #pragma unroll
        for (int k = 0; k < K; k++)
            acc[k] = fma(w, loadV(g + k * n, nrow, xx0, W, in), acc[k]);
    }
    storeSums(sums, n, row, x0, W, acc, sumW);
}

// The fast mode's box moments: planes v g_k, v |g|^2, v before the box sums.
__kernel void moments_init(__global const float* g, __global const float* valid, __global float* F, int W, int H)
{
    const int x = get_global_id(0), y = get_global_id(1);
    if (x >= W || y >= H)
        return;
    const int n = W * H, i = y * W + x;
    const float v = valid[i];
    float m2 = 0.0f;
    #pragma unroll
    for (int k = 0; k < K; k++)
    {
        const float gk = g[k * n + i];
        F[k * n + i] = v * gk;
        m2 += gk * gk;
    }
    F[K * n + i] = v * m2;
    F[(K + 1) * n + i] = v;
}

// Sums over [-h, h] along x (axis 1) or y (axis 0), clipped to the image, in the order of the
// offsets (an offset outside adds 0, which leaves a sum unchanged), of the K + 2 planes of the
// moments; 8 samples along x per work-item.
__kernel void box_sum(__global const float* in, __global float* out, int W, int H, int h, int axis)
{
    const int x0 = get_global_id(0) * VW, y = get_global_id(1);
    if (x0 >= W || y >= H)
        return;
    const int n = W * H, row = y * W;
    floatV acc[K + 2];
    #pragma unroll
    for (int p = 0; p < K + 2; p++)
        acc[p] = (floatV)(0.0f);
    if (axis)
    {
        for (int d = -h; d <= h; d++)
        {
            const bool in_ = insideV(x0 + d, W);
            #pragma unroll
            for (int p = 0; p < K + 2; p++)
                acc[p] += loadV(in + p * n, row, x0 + d, W, in_);
        }
    }
    else
    {
        const bool self = insideV(x0, W);
        const int lo = max(-h, -y), hi = min(h, H - 1 - y);
        for (int d = lo; d <= hi; d++)
        {
            #pragma unroll
            for (int p = 0; p < K + 2; p++)
                acc[p] += loadV(in + p * n, row + d * W, x0, W, self);
        }
    }
    #pragma unroll
    for (int p = 0; p < K + 2; p++)
        storeV(acc[p], out + p * n, row, x0, W);
}

// Sums -> the K means, the mean squared norm and the share of the box that exists.
__kernel void moments_normalize(__global float* F, int W, int H, float invVolume)
{
    const int x = get_global_id(0), y = get_global_id(1);
    if (x >= W || y >= H)
        return;
    const int n = W * H, i = y * W + x;
    const float cnt = F[(K + 1) * n + i];
    const float inv = cnt > 0.0f ? 1.0f / cnt : 0.0f;
    for (int k = 0; k <= K; k++)
        F[k * n + i] *= inv;
    F[(K + 1) * n + i] = cnt * invVolume;
}

// The fast mode's cells over boxes (CellStage of kernels.simd.hpp): the gradients of a box as an
// isotropic Gaussian around their mean, the expected range weight and weighted gradient. The box's
// share that exists (plane K + 1) is 0 outside the image.
__kernel void smooth_moments(__global const float* g, __global const float* F, __global float* sums,
                             __global const int* tdx, __global const int* tdy, __global const float* logW,
                             int t0, int count, int W, int H, float S2)
{
    const int x0 = get_global_id(0) * VW, y = get_global_id(1);
    if (x0 >= W || y >= H)
        return;
    const int n = W * H, row = y * W;
    floatV cen[K], acc[K], sumW;
    loadSums(g, sums, n, row, x0, W, cen, acc, &sumW);
    const floatV invK = (floatV)(1.0f / (float)K), vS2 = (floatV)(S2);
    for (int t = t0; t < t0 + count; t++)
    {
        const int yy = y + tdy[t];
        if (yy < 0 || yy >= H)
            continue;
        const int nrow = yy * W, xx0 = x0 + tdx[t];
        const bool in = insideV(xx0, W);
        floatV d2 = (floatV)(0.0f), mm = (floatV)(0.0f);
        #pragma unroll
        for (int k = 0; k < K; k++)
        {
            const floatV mu = loadV(F + k * n, nrow, xx0, W, in);
            const floatV e = mu - cen[k];
            d2 = fma(e, e, d2);
            mm = fma(mu, mu, mm);
        }
        const floatV tau2 = fmax(loadV(F + K * n, nrow, xx0, W, in) - mm, (floatV)(0.0f)) * invK;
        const floatV inv = 1.0f / (vS2 + tau2);
        const floatV f = vS2 * inv;
        floatV pw = (floatV)(1.0f);
        #pragma unroll
        for (int k = 1; k < K; k += 2)
            pw = pw * f;
        floatV w = pw * exp2V(fma(d2 * inv, (floatV)(-0.72134752044448170368f), (floatV)(logW[t])));
        w = w * loadV(F + (K + 1) * n, nrow, xx0, W, in);
        sumW += w;
        // w (f mu + (1 - f) g) = w g + w f (mu - g)
        const floatV wf = w * f;
        #pragma unroll
        for (int k = 0; k < K; k++)
            acc[k] = fma(wf, loadV(F + k * n, nrow, xx0, W, in) - cen[k], fma(w, cen[k], acc[k]));
    }
    storeSums(sums, n, row, x0, W, acc, sumW);
}

// G_theta = weighted gradient / sum of weights; 0 at missing samples.
__kernel void smooth_finish(__global const float* sums, __global const float* valid, __global float* G, int W, int H)
{
    const int x = get_global_id(0), y = get_global_id(1);
    if (x >= W || y >= H)
        return;
    const int n = W * H, i = y * W + x;
    const bool ok = valid[i] != 0.0f;
    #pragma unroll
    for (int k = 0; k < K; k++)
        G[k * n + i] = ok ? sums[(k + 1) * n + i] / sums[i] : 0.0f;
}

// Level 0 of the min-max stack of component k; missing samples are neutral.
__kernel void stack_init(__global const float* G, __global const float* valid, __global float* mn,
                         __global float* mx, int W, int H, int k)
{
    const int x = get_global_id(0), y = get_global_id(1);
    if (x >= W || y >= H)
        return;
    const int i = y * W + x;
    const bool ok = valid[i] != 0.0f;
    const float v = G[k * W * H + i];
    mn[i] = ok ? v : INFINITY;
    mx[i] = ok ? v : -INFINITY;
}

inline intV loadIntV(__global const int* plane, int row, int x0, int W)
{
    if (x0 + VW <= W)
        return vload8(0, plane + row + x0);
    int t[VW];
    for (int l = 0; l < VW; l++)
        t[l] = x0 + l < W ? plane[row + x0 + l] : 0;
    return vload8(0, t);
}

STORE_LANES(storeIntV, int, intV)

// The values at x - d, x, x + d of a row, where x -+ d lies outside the image the value at x
// (an offset outside is ignored by a min or a max).
inline void neighboursV(__global const float* plane, int row, int x0, int d, int W, floatV* left, floatV* mid,
                        floatV* right)
{
    const intV x = (intV)(x0) + (intV)(0, 1, 2, 3, 4, 5, 6, 7);
    *mid = loadV(plane, row, x0, W, insideV(x0, W));
    *left = select(*mid, loadV(plane, row, x0 - d, W, insideV(x0 - d, W)), x - d >= 0);
    *right = select(*mid, loadV(plane, row, x0 + d, W, insideV(x0 + d, W)), x + d < W);
}

// Level `level` of the min-max stack of component k from the level below, and Eq. 10 on it with
// "<=": a sample that fails keeps level - 1. The square of the level below grows by d on each
// side: min and max over the offsets {-d, 0, +d} along x and y (offsets outside the image
// ignored), the two separable passes of the CPU path in one; 8 samples along x per work-item.
__kernel void stack_level(__global const float* mnIn, __global const float* mxIn, __global float* mnOut,
                          __global float* mxOut, __global const float* G, __global int* best, int W, int H, int k,
                          int d, int level, float R)
{
    const int x0 = get_global_id(0) * VW, y = get_global_id(1);
    if (x0 >= W || y >= H)
        return;
    const int row = y * W;
    const int rows[3] = {(y - d >= 0 ? y - d : y) * W, row, (y + d < H ? y + d : y) * W};
    floatV a = (floatV)(INFINITY), b = (floatV)(-INFINITY);
    for (int r = 0; r < 3; r++)
    {
        floatV l, m, q;
        neighboursV(mnIn, rows[r], x0, d, W, &l, &m, &q);
        a = fmin(a, fmin(l, fmin(m, q)));
        neighboursV(mxIn, rows[r], x0, d, W, &l, &m, &q);
        b = fmax(b, fmax(l, fmax(m, q)));
    }
    storeV(a, mnOut, row, x0, W);
    storeV(b, mxOut, row, x0, W);
    const floatV v = loadV(G + k * W * H, row, x0, W, insideV(x0, W));
    const intV cur = loadIntV(best, row, x0, W);
    const intV fail = (b > v + R) | (a < v - R);
    storeIntV(select(cur, (intV)(level - 1), (cur >= level) & fail), best, row, x0, W);
}

// Best level -> region half-width; -1 at missing samples.
__kernel void region_radius(__global const int* best, __global const float* valid, __global const int* levelRadius,
                            __global int* radius, int W, int H)
{
    const int x = get_global_id(0), y = get_global_id(1);
    if (x >= W || y >= H)
        return;
    const int i = y * W + x;
    radius[i] = valid[i] != 0.0f ? levelRadius[best[i]] : -1;
}

// Eqs. 6-9: the detail against the plane tilted by G_theta, averaged over the taps of the region
// (Chebyshev norm <= the sample's radius), added to the sample. Missing samples keep their value
// (the host restores the original).
__kernel void detail(__global const float* I, __global const float* G, __global const int* radius,
                     __global const float* valid, __global float* out, __global const int* tdx, __global const int* tdy,
                     __global const float* logW, __global const float* tcheb, __global const int* endForRadius,
                     int W, int H, float scale, int masked)
{
    const int x0 = get_global_id(0) * VW, y = get_global_id(1);
    if (x0 >= W || y >= H)
        return;
    const int n = W * H, row = y * W;
    const bool self = insideV(x0, W);
    int rho[VW];
    int rhoMax = -1, rhoMin = INT_MAX;
    for (int l = 0; l < VW; l++)
    {
        rho[l] = x0 + l < W ? radius[row + x0 + l] : -1;
        rhoMax = max(rhoMax, rho[l]);
        rhoMin = min(rhoMin, rho[l]);
    }
    floatV cen[C], gx[C], gy[C], acc[C];
    #pragma unroll
    for (int c = 0; c < C; c++)
    {
        cen[c] = loadV(I + c * n, row, x0, W, self);
        gx[c] = loadV(G + (c * 2) * n, row, x0, W, self);
        gy[c] = loadV(G + (c * 2 + 1) * n, row, x0, W, self);
        acc[c] = (floatV)(0.0f);
    }
    if (rhoMax < 0)
    {
        #pragma unroll
        for (int c = 0; c < C; c++)
            storeV(cen[c], out + c * n, row, x0, W);
        return;
    }
    float rf[VW];
    for (int l = 0; l < VW; l++)
        rf[l] = (float)rho[l];
    const floatV rad = vload8(0, rf);
    floatV sumW = (floatV)(0.0f);
    const int count = endForRadius[rhoMax];
    // Taps inside every lane's region need no region test.
    const int common = rhoMin < 0 ? 0 : endForRadius[rhoMin];
    for (int t = 0; t < count; t++)
    {
        const int yy = y + tdy[t];
        if (yy < 0 || yy >= H)
            continue;
        const int nrow = yy * W, xx0 = x0 + tdx[t];
        const bool in = insideV(xx0, W);
        const floatV zx = (floatV)((float)tdx[t]), zy = (floatV)((float)tdy[t]);
        // The details are computed twice rather than kept (see smooth_taps).
        floatV d2 = (floatV)(0.0f);
        #pragma unroll
        for (int c = 0; c < C; c++)
        {
            const floatV p = fma(gy[c], zy, fma(gx[c], zx, cen[c]));
            const floatV det = loadV(I + c * n, nrow, xx0, W, in) - p;
            d2 = fma(det, det, d2);
        }
        floatV w = exp2V(fma(d2, (floatV)(scale), (floatV)(logW[t])));
        if (t >= common)
            w = select((floatV)(0.0f), w, rad >= tcheb[t]);
        if (masked || !in)
            w *= loadV(valid, nrow, xx0, W, in);
        sumW += w;
        #pragma unroll
        for (int c = 0; c < C; c++)
        {
            const floatV p = fma(gy[c], zy, fma(gx[c], zx, cen[c]));
            acc[c] = fma(w, loadV(I + c * n, nrow, xx0, W, in) - p, acc[c]);
        }
    }
    #pragma unroll
    for (int c = 0; c < C; c++)
    {
        // Missing samples (radius -1) have no weight: they keep their value.
        const floatV o = select(cen[c] + acc[c] / sumW, cen[c], rad < 0.0f);
        storeV(o, out + c * n, row, x0, W);
    }
}

// C planes -> interleaved CV_32FC(C); missing samples take the input's value.
__kernel void finish(__global const float* out, __global const float* valid, __global const float* src,
                     __global float* dst, int W, int H)
{
    const int x = get_global_id(0), y = get_global_id(1);
    if (x >= W || y >= H)
        return;
    const int n = W * H, i = y * W + x;
    const bool ok = valid[i] != 0.0f;
    #pragma unroll
    for (int c = 0; c < C; c++)
        dst[i * C + c] = ok ? out[c * n + i] : src[i * C + c];
}
