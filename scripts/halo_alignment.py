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

from halo_scenes import base_layer, halo, reflectance

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def scene(width, height, knots):
    x = np.arange(width, dtype=np.float64)
    profile = np.interp(x, [k[0] for k in knots], [k[1] for k in knots])
    illumination = np.tile(profile, (height, 1)).astype(np.float32)
    return illumination, reflectance("stripes", width, height)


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
            illumination, refl = scene(width, height, knots)
            tri_halo = halo(illumination, knots, base_layer(tri, cv, illumination, refl, 0), math.log(5))
            bil_halo = halo(illumination, knots, base_layer(tri, cv, illumination, refl, 1), math.log(5))
            ratios.append(tri_halo / max(bil_halo, 1e-12))
        print("  ramp %3d px, %d dec: %s   (largest %.2f)"
              % (ramp_width, decades, " ".join("%.2f" % r for r in ratios), max(ratios)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
