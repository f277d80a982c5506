#!/usr/bin/python3
"""Halo of TonemapTrilateral beside steep ramps at every position of the ramp in the reduced cells.

The ramps of test_tonemap_halo.cpp (log10 illumination rising by 3 decades over 6, 24 or 96 px or by
5 decades over 24 px, widths for a 1024-px image and scaled with it, times stripes of +-0.1 decades)
are moved by 0, 1, ..., f - 1 pixels (f the reduction factor of the default sigma: 7 at 1024, 3 at
512): the test's scenes sit at one position in the cells, and a method tuned on them must also hold
at the others. Prints the halo ratio, trilateral / the same pipeline with the bilateral base, at
the target contrast ln 5 (the measure of the test: largest deviation of the column means of the
displayed log luminance from the plateau within 200 px, scaled, over the plateau-to-plateau contrast).

  /usr/bin/python3 scripts/halo_alignment.py [--build build] [--width 1024]

Needs the standalone build's Python binding (build/python) and Debian's python3 with numpy and cv2.
"""
import argparse
import math
import os
import sys

import numpy as np

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def scene(width, height, knots):
    x = np.arange(width, dtype=np.float64)
    profile = np.interp(x, [k[0] for k in knots], [k[1] for k in knots])
    illumination = np.tile(profile, (height, 1)).astype(np.float32)
    half = max(2, round(4.0 * width / 1024))
    stripes = np.where((np.arange(height) // half) % 2 == 1, -0.1, 0.1).astype(np.float32)
    return illumination, np.tile(stripes[:, None], (1, width))


def base_layer(tri, cv, illumination, reflectance, base_filter):
    lin = np.power(10.0, illumination + reflectance).astype(np.float32)
    t = tri.createTonemapTrilateral()
    t.setBaseFilter(base_filter)
    t.process(cv.merge([lin, lin, lin]))
    return t.getBaseLayer()


def halo(illumination, knots, base, contrast):
    """The measure of test_tonemap_halo.cpp for a profile with two flat parts."""
    width, height = base.shape[1], base.shape[0]
    flat = np.sort(base.ravel())
    b_lo = flat[int(round(0.01 * (flat.size - 1)))]
    b_hi = flat[int(round(0.99 * (flat.size - 1)))]
    k = min(1.0, contrast / (math.log(10.0) * (b_hi - b_lo)))
    shown = k * (base - b_hi) + (illumination - base)
    cm = shown[height // 4: height - height // 4].mean(axis=0, dtype=np.float64)
    reach = round(200.0 * width / 1024)
    x_lo = min(width - 1, int(math.floor(knots[0][0]))) + 1   # the low plateau: columns 0 .. x_lo - 1
    x_hi = max(0, int(math.ceil(knots[-1][0])))              # the high one: x_hi .. width - 1
    worst, levels = 0.0, []
    for x0, x1 in ((0, x_lo), (x_hi, width)):
        part = cm[x0:x1]
        level = np.sort(part)[part.size // 2]
        levels.append(level)
        xs = np.arange(x0, x1)
        near = ((x0 > 0) & (xs - x0 < reach)) | ((x1 < width) & (x1 - 1 - xs < reach))
        worst = max(worst, float(np.max(np.abs(part[near] - level))))
    return worst / abs(levels[1] - levels[0])


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build", default=os.path.join(REPO, "build"), help="standalone build folder")
    ap.add_argument("--width", type=int, default=1024, help="image width (height width / 16)")
    args = ap.parse_args()
    sys.path.insert(0, os.path.join(args.build, "python"))
    import cv2 as cv
    import opencv_trilateral as tri

    width, height = args.width, max(32, args.width // 16)
    u, c = width / 1024.0, width / 2
    factor = max(1, round(0.02 * width / 3.0))   # reductionFactorFor(the default sigma)
    print("width %d, reduction factor %d: halo ratio trilateral / bilateral base at ln 5, per shift 0 .. %d px"
          % (width, factor, factor - 1))
    for ramp_width, decades in ((6, 3), (24, 3), (24, 5), (96, 3)):
        w = max(1.0, round(ramp_width * u))
        ratios = []
        for shift in range(factor):
            knots = [(c + shift - w / 2, -decades / 2.0), (c + shift + w / 2, decades / 2.0)]
            illumination, reflectance = scene(width, height, knots)
            tri_halo = halo(illumination, knots, base_layer(tri, cv, illumination, reflectance, 0), math.log(5))
            bil_halo = halo(illumination, knots, base_layer(tri, cv, illumination, reflectance, 1), math.log(5))
            ratios.append(tri_halo / max(bil_halo, 1e-12))
        print("  ramp %3d px, %d dec: %s   (largest %.2f)"
              % (ramp_width, decades, " ".join("%.2f" % r for r in ratios), max(ratios)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
