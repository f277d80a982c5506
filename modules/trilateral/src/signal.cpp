// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

#include "precomp.hpp"
#include "signal.hpp"

namespace cv {
namespace trilateral {
namespace impl {

Layout Layout::of(const Mat& m)
{
    Layout L;
    for (int i = 0; i < m.dims; i++)
        if (m.size[i] > 1)
            L.size[L.ndims++] = m.size[i];
    ptrdiff_t s = 1;
    for (int a = L.ndims - 1; a >= 0; a--)
    {
        L.step[a] = s;
        s *= L.size[a];
    }
    L.total = (size_t)s;
    return L;
}

void Layout::lineCoords(size_t line, int* coords) const
{
    for (int a = ndims - 2; a >= 0; a--)
    {
        coords[a] = (int)(line % (size_t)size[a]);
        line /= (size_t)size[a];
    }
}

int Layout::maxReach() const
{
    double r2 = 0;
    for (int a = 0; a < ndims; a++)
        r2 += (double)(size[a] - 1) * (size[a] - 1);
    return (int)std::min(std::ceil(std::sqrt(r2)), (double)(INT_MAX - 1));
}

namespace {

template<typename T> inline bool isFiniteValue(T) { return true; }
template<> inline bool isFiniteValue<float>(float v) { return isFinite(v); }
template<> inline bool isFiniteValue<double>(double v) { return isFinite(v); }

//! Calls body(i0, i1) over [0, n) in parallel, in fixed pieces.
template<typename Body>
void forEachPiece(size_t n, const Body& body)
{
    const size_t piece = 1 << 16;
    parallel_for_(Range(0, (int)((n + piece - 1) / piece)), [&](const Range& r) {
        body((size_t)r.start * piece, std::min(n, (size_t)r.end * piece));
    });
}

template<typename ST, typename WT>
void toPlanarT(const Mat& src, Field<WT>& field, Field<WT>& valid)
{
    const int C = src.channels();
    const size_t n = src.total();
    const ST* s = src.ptr<ST>();
    field.create(C, n);
    valid.release();
    std::vector<uchar> bad((n + (1 << 16) - 1) >> 16, 0);
    forEachPiece(n, [&](size_t i0, size_t i1) {
        bool any = false;
        for (size_t i = i0; i < i1; i++)
            for (int c = 0; c < C; c++)
            {
                const ST v = s[i * C + c];
                any = any || !isFiniteValue(v);
                field.data[(size_t)c * n + i] = (WT)v;
            }
        bad[i0 >> 16] = any ? 1 : 0;
    });
    if (std::find(bad.begin(), bad.end(), 1) == bad.end())
        return;
    valid.create(1, n);
    forEachPiece(n, [&](size_t i0, size_t i1) {
        for (size_t i = i0; i < i1; i++)
        {
            bool ok = true;
            for (int c = 0; c < C; c++)
                ok = ok && isFiniteValue(s[i * C + c]);
            valid.data[i] = ok ? (WT)1 : (WT)0;
            if (!ok)
                for (int c = 0; c < C; c++)
                    field.data[(size_t)c * n + i] = 0;
        }
    });
}

template<typename WT, typename DT>
void fromPlanarT(const Field<WT>& field, const Field<WT>& valid, const Mat& original, Mat& dst)
{
    const int C = dst.channels();
    const size_t n = field.total;
    DT* d = dst.ptr<DT>();
    const DT* o = original.ptr<DT>();
    forEachPiece(n, [&](size_t i0, size_t i1) {
        for (size_t i = i0; i < i1; i++)
        {
            if (!valid.empty() && valid.data[i] == 0)
            {
                for (int c = 0; c < C; c++)
                    d[i * C + c] = o[i * C + c];
                continue;
            }
            for (int c = 0; c < C; c++)
                d[i * C + c] = saturate_cast<DT>(field.data[(size_t)c * n + i]);
        }
    });
}

} // namespace

template<typename WT>
void toPlanar(const Mat& src, Field<WT>& field, Field<WT>& valid)
{
    CV_Assert(src.isContinuous());
    switch (src.depth())
    {
    case CV_8U:  toPlanarT<uchar, WT>(src, field, valid); break;
    case CV_16U: toPlanarT<ushort, WT>(src, field, valid); break;
    case CV_32F: toPlanarT<float, WT>(src, field, valid); break;
    case CV_64F: toPlanarT<double, WT>(src, field, valid); break;
    default: CV_Error(Error::StsUnsupportedFormat, "src: unsupported depth");
    }
}

template<typename WT>
void fromPlanar(const Field<WT>& field, const Field<WT>& valid, const Mat& original, Mat& dst)
{
    CV_Assert(dst.isContinuous() && original.isContinuous());
    CV_Assert(dst.total() == field.total && dst.channels() == field.components);
    switch (dst.depth())
    {
    case CV_8U:  fromPlanarT<WT, uchar>(field, valid, original, dst); break;
    case CV_16U: fromPlanarT<WT, ushort>(field, valid, original, dst); break;
    case CV_32F: fromPlanarT<WT, float>(field, valid, original, dst); break;
    case CV_64F: fromPlanarT<WT, double>(field, valid, original, dst); break;
    default: CV_Error(Error::StsUnsupportedFormat, "dst: unsupported depth");
    }
}

template<typename WT>
void planarToMat(const Field<WT>& field, const Mat& shape, OutputArray dst)
{
    const int K = field.components;
    CV_Assert(K >= 1 && K <= CV_CN_MAX && field.total == shape.total());
    dst.create(shape.dims, shape.size.p, CV_MAKETYPE(DataType<WT>::depth, K));
    Mat d = dst.getMat();
    CV_Assert(d.isContinuous());
    WT* p = d.ptr<WT>();
    const size_t n = field.total;
    for (size_t i = 0; i < n; i++)
        for (int k = 0; k < K; k++)
            p[i * K + k] = field.data[(size_t)k * n + i];
}

template<typename WT>
void matToPlanar(const Mat& srcIn, Field<WT>& field)
{
    Mat src = srcIn.isContinuous() ? srcIn : srcIn.clone();
    const int K = src.channels();
    const size_t n = src.total();
    Mat conv;
    if (src.depth() != DataType<WT>::depth)
    {
        src.convertTo(conv, DataType<WT>::depth);
        src = conv;
    }
    field.create(K, n);
    const WT* s = src.ptr<WT>();
    for (size_t i = 0; i < n; i++)
        for (int k = 0; k < K; k++)
            field.data[(size_t)k * n + i] = s[i * K + k];
}

template<typename WT>
void validityToPlanar(InputArray validArr, const Mat& shape, Field<WT>& field)
{
    field.release();
    if (validArr.empty())
        return;
    Mat v = validArr.getMat();
    CV_CheckTypeEQ(v.type(), CV_8UC1, "valid must be CV_8UC1");
    checkSameSignal(v, shape, "valid", "signal");
    if (!v.isContinuous())
        v = v.clone();
    const size_t n = v.total();
    field.create(1, n);
    const uchar* p = v.ptr<uchar>();
    for (size_t i = 0; i < n; i++)
        field.data[i] = p[i] ? (WT)1 : (WT)0;
}

template<typename WT>
void zeroInvalid(Field<WT>& field, const Field<WT>& valid)
{
    if (valid.empty())
        return;
    for (size_t i = 0; i < valid.total; i++)
        if (valid.data[i] == 0)
            for (int k = 0; k < field.components; k++)
                field.plane(k)[i] = 0;
}

void checkSignalType(bool empty, int depth, int channels, const char* name)
{
    if (empty)
        CV_Error_(Error::StsBadArg, ("%s is empty", name));
    if (depth != CV_8U && depth != CV_16U && depth != CV_32F && depth != CV_64F)
        CV_Error_(Error::StsUnsupportedFormat, ("%s: depth must be CV_8U, CV_16U, CV_32F or CV_64F", name));
    if (channels < 1 || channels > 4)
        CV_Error_(Error::StsUnsupportedFormat, ("%s: 1 to 4 channels are supported, got %d", name, channels));
}

void checkSignal(const Mat& src, const char* name)
{
    checkSignalType(src.empty(), src.depth(), src.channels(), name);
}

void checkSameSignal(const Mat& a, const Mat& b, const char* nameA, const char* nameB)
{
    const Layout la = Layout::of(a), lb = Layout::of(b);
    bool same = la.ndims == lb.ndims;
    for (int i = 0; same && i < la.ndims; i++)
        same = la.size[i] == lb.size[i];
    if (!same)
        CV_Error_(Error::StsUnmatchedSizes, ("%s and %s must describe the same signal (same non-singleton sizes)", nameA, nameB));
}

#define TRILATERAL_INSTANTIATE_SIGNAL(WT) \
    template void toPlanar<WT>(const Mat&, Field<WT>&, Field<WT>&); \
    template void fromPlanar<WT>(const Field<WT>&, const Field<WT>&, const Mat&, Mat&); \
    template void planarToMat<WT>(const Field<WT>&, const Mat&, OutputArray); \
    template void matToPlanar<WT>(const Mat&, Field<WT>&); \
    template void validityToPlanar<WT>(InputArray, const Mat&, Field<WT>&); \
    template void zeroInvalid<WT>(Field<WT>&, const Field<WT>&);
TRILATERAL_INSTANTIATE_SIGNAL(float)
TRILATERAL_INSTANTIATE_SIGNAL(double)
#undef TRILATERAL_INSTANTIATE_SIGNAL

}}} // namespace cv::trilateral::impl
