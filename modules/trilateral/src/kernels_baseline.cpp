// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The kernels compiled for the compiler's baseline instruction set.
#define TRILATERAL_ISA baseline
#define TRILATERAL_ISA_COMPILED 1
#include "kernels.simd.hpp"
