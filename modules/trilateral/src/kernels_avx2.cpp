// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The kernels for AVX2 + FMA; the build system adds -mavx2 -mfma to this file on x86-64.
#define TRILATERAL_ISA avx2
#if defined(__AVX2__) && defined(__FMA__)
#  define TRILATERAL_ISA_COMPILED 1
#else
#  define TRILATERAL_ISA_COMPILED 0
#endif
#include "kernels.simd.hpp"
