// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

#ifndef OPENCV_TRILATERAL_SIGNAL_HPP
#define OPENCV_TRILATERAL_SIGNAL_HPP

#include "opencv2/core.hpp"
#include "scratch_pool.hpp"
#include <vector>

namespace cv {
namespace trilateral {
namespace impl {

//! The most dimensions a cv::Mat can have (CV_MAX_DIM of the C API).
enum { kMaxDims = 32 };

/** The spatial axes of a signal: the axes of a cv::Mat whose size is > 1, outermost first.
Dropping singleton axes does not change the row-major order of the elements, so element i of a
continuous Mat is sample i of the signal. Internal buffers are planar: component k of a field
occupies elements [k*total, (k+1)*total). */
struct Layout
{
    int ndims = 0;                 //!< number of spatial axes D (0: a single sample)
    int size[kMaxDims] = {};     //!< extent of each axis, outermost first
    ptrdiff_t step[kMaxDims] = {}; //!< element stride of each axis
    size_t total = 1;              //!< number of samples

    static Layout of(const Mat& m);

    int width() const { return ndims > 0 ? size[ndims - 1] : 1; }
    size_t lines() const { return total / (size_t)width(); }
    //! Coordinates along the outer axes (all but the innermost) of line `line`.
    void lineCoords(size_t line, int* coords) const;
    //! The memory axis of gradient component `a` (component 0 is the innermost axis).
    int axisOfComponent(int a) const { return ndims - 1 - a; }
    //! Length of the longest offset between two samples, rounded up (the diagonal): a ball of this
    //! radius around any sample holds the whole signal, so no window needs to reach further.
    int maxReach() const;
};

/** A multi-component planar field of WT over a Layout. */
template<typename WT>
struct Field
{
    Mat storage;            //!< owns the data unless the field wraps external memory
    WT* data = nullptr;
    int components = 0;
    size_t total = 0;

    void create(int K, size_t n)
    {
        components = K;
        total = n;
        storage.allocator = scratchAllocator();   // reused by the next call (scratch_pool.hpp)
        storage.create(1, (int)std::max<size_t>(1, (size_t)K * n), DataType<WT>::type);
        data = storage.ptr<WT>();
    }
    void wrap(WT* p, int K, size_t n) { storage.release(); data = p; components = K; total = n; }
    void release() { storage.release(); data = nullptr; components = 0; total = 0; }
    WT* plane(int k) { return data + (size_t)k * total; }
    const WT* plane(int k) const { return data + (size_t)k * total; }
    bool empty() const { return data == nullptr; }
};

/** Copies a continuous Mat (any supported depth, C channels) into a planar field of WT.
Non-finite samples (any channel) are replaced by 0 and flagged 0 in `valid`, which is created only
when such samples exist (valid.empty() means every sample is finite). */
template<typename WT>
void toPlanar(const Mat& src, Field<WT>& field, Field<WT>& valid);

/** Writes a planar field into dst (already created with the signal's size and type), rounding and
saturating for integer depths. Where `valid` is 0 the sample of `original` is copied instead. */
template<typename WT>
void fromPlanar(const Field<WT>& field, const Field<WT>& valid, const Mat& original, Mat& dst);

/** Interleaves a planar field into a Mat of the given size (dims/sizes of `shape`) with K channels. */
template<typename WT>
void planarToMat(const Field<WT>& field, const Mat& shape, OutputArray dst);

/** Reads a Mat of the signal's shape with K channels (CV_32F/CV_64F) into a planar field. */
template<typename WT>
void matToPlanar(const Mat& src, Field<WT>& field);

/** Reads an optional CV_8UC1 validity map into a 0/1 plane; empty when the map is empty. */
template<typename WT>
void validityToPlanar(InputArray valid, const Mat& shape, Field<WT>& field);

/** Sets every component of `field` to 0 where `valid` is 0, so that missing samples hold finite
values (their weights are zeroed by the kernels, and 0 * NaN would not be 0). */
template<typename WT>
void zeroInvalid(Field<WT>& field, const Field<WT>& valid);

//! Throws unless src is a non-empty CV_8U/16U/32F/64F signal with 1 to 4 channels.
void checkSignal(const Mat& src, const char* name);
//! The same check from the properties of an array that may not be mapped to the host.
void checkSignalType(bool empty, int depth, int channels, const char* name);

//! Throws unless a and b have the same number of samples in the same spatial layout.
void checkSameSignal(const Mat& a, const Mat& b, const char* nameA, const char* nameB);

}}} // namespace cv::trilateral::impl

#endif
