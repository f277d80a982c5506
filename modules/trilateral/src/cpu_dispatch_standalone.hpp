// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

#ifndef OPENCV_TRILATERAL_CPU_DISPATCH_STANDALONE_HPP
#define OPENCV_TRILATERAL_CPU_DISPATCH_STANDALONE_HPP

// Outside OpenCV's build only (precomp.hpp includes it first): the macros that OpenCV's
// cv_cpu_dispatch.h defines for OpenCV's own sources and not for others. cmake/dispatch.cmake sets
// the definitions OpenCV's build sets (CV_CPU_COMPILE_<feature> and CV_CPU_DISPATCH_MODE on a copy
// compiled for an instruction set, CV_CPU_DISPATCH_COMPILE_<set> for every set compiled in); from
// them come the feature macros that select the universal intrinsics, the namespace of each copy,
// and CV_CPU_DISPATCH with OpenCV's own per-set helpers (cv_cpu_helper.h).

#ifdef __OPENCV_BUILD
#error "inside OpenCV's build, OpenCV's cv_cpu_dispatch.h defines all of this"
#endif

#if defined CV_CPU_COMPILE_SSE3 || defined CV_CPU_COMPILE_AVX2 || defined CV_CPU_COMPILE_AVX_512F
#  include <immintrin.h>
#endif
#ifdef CV_CPU_COMPILE_SSE3
#  define CV_SSE3 1
#endif
#ifdef CV_CPU_COMPILE_SSSE3
#  define CV_SSSE3 1
#endif
#ifdef CV_CPU_COMPILE_SSE4_1
#  define CV_SSE4_1 1
#endif
#ifdef CV_CPU_COMPILE_SSE4_2
#  define CV_SSE4_2 1
#endif
#ifdef CV_CPU_COMPILE_AVX
#  define CV_AVX 1
#endif
#ifdef CV_CPU_COMPILE_FP16
#  define CV_FP16 1
#endif
#ifdef CV_CPU_COMPILE_FMA3
#  define CV_FMA3 1
#endif
#ifdef CV_CPU_COMPILE_AVX2
#  define CV_AVX2 1
#endif
#ifdef CV_CPU_COMPILE_AVX_512F
#  define CV_AVX_512F 1
#endif
#ifdef CV_CPU_COMPILE_AVX512_COMMON
#  define CV_AVX512_COMMON 1
#  define CV_AVX_512CD 1
#endif
#ifdef CV_CPU_COMPILE_AVX512_SKX
#  define CV_AVX512_SKX 1
#  define CV_AVX_512VL 1
#  define CV_AVX_512BW 1
#  define CV_AVX_512DQ 1
#endif

#ifdef CV_CPU_DISPATCH_MODE
#  define CV_CPU_OPTIMIZATION_NAMESPACE __CV_CAT(opt_, CV_CPU_DISPATCH_MODE)
#  define CV_CPU_OPTIMIZATION_NAMESPACE_BEGIN namespace __CV_CAT(opt_, CV_CPU_DISPATCH_MODE) {
#  define CV_CPU_OPTIMIZATION_NAMESPACE_END }
#else
#  define CV_CPU_OPTIMIZATION_NAMESPACE cpu_baseline
#  define CV_CPU_OPTIMIZATION_NAMESPACE_BEGIN namespace cpu_baseline {
#  define CV_CPU_OPTIMIZATION_NAMESPACE_END }
#  define CV_CPU_BASELINE_MODE 1
#endif

// CV_CPU_CALL_<set>: for a set compiled in, "if the CPU has it (cv::checkHardwareSupport, so
// OPENCV_CPU_DISABLE and cv::setUseOptimized count), return opt_<set>::fn(args)".
#ifndef CV_DISABLE_OPTIMIZATION
#  define CV_ENABLE_INTRINSICS 1
#endif
#include "opencv2/core/cvdef.h"
#include "opencv2/core/cv_cpu_helper.h"

#define __CV_CPU_DISPATCH_CHAIN_END(fn, args, mode, ...)  /* done */
#define __CV_CPU_DISPATCH(fn, args, mode, ...) __CV_EXPAND(__CV_CPU_DISPATCH_CHAIN_ ## mode(fn, args, __VA_ARGS__))
#define __CV_CPU_DISPATCH_EXPAND(fn, args, ...) __CV_EXPAND(__CV_CPU_DISPATCH(fn, args, __VA_ARGS__))
#define CV_CPU_DISPATCH(fn, args, ...) __CV_CPU_DISPATCH_EXPAND(fn, args, __VA_ARGS__, END)

#endif
