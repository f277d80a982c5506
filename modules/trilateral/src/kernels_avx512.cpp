// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The kernels for AVX-512 (F, BW, DQ, VL); the build system adds the flags to this file on x86-64.
#define TRILATERAL_ISA avx512
#if defined(__AVX512F__) && defined(__AVX512BW__) && defined(__AVX512DQ__) && defined(__AVX512VL__) && defined(__FMA__)
#  define TRILATERAL_ISA_COMPILED 1
#else
#  define TRILATERAL_ISA_COMPILED 0
#endif
#include "kernels.simd.hpp"
