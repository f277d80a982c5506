// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

#ifndef OPENCV_TRILATERAL_SCRATCH_POOL_HPP
#define OPENCV_TRILATERAL_SCRATCH_POOL_HPP

// The filters' scratch memory: a process-wide pool that keeps freed buffers for the next call.
//
// Why: a multi-channel signal's gradient fields are single blocks of several planes, large
// enough that the C library maps them fresh from the system at every call and returns them at
// the end; touching them again costs a page fault per page. The pool hands the same blocks to the
// next call instead (the README's speed section has the figures).

#include "opencv2/core.hpp"

namespace cv {
namespace trilateral {
namespace impl {

/** The pool's allocator: a Mat created with it takes the smallest free block of the pool that
holds its data with at most an eighth to spare, and gives the block back when its last reference
goes. Where no block fits, the free blocks are freed before a new one is allocated, so that the C
library can reuse their memory (a call's peak stays about what it is without the pool). A block
given back stays in the pool while the pool's free blocks then hold at most the limit, and is
freed otherwise. The limit is OPENCV_TRILATERAL_BUFFERPOOL_LIMIT
(bytes, read once; default 128 MiB, as OpenCV's OpenCL buffer pool; 0 keeps nothing). Thread-safe. */
MatAllocator* scratchAllocator();

//! n elements of `type` (a 1 x n Mat, n >= 1) from the pool.
Mat scratchMat(size_t n, int type);

} // namespace impl
}} // namespace cv::trilateral

#endif
