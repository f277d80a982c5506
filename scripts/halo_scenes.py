#!/usr/bin/python3
"""Halo of TonemapTrilateral beside gentle ramps, ridges and valleys under three kinds of texture.

The scenes of test_tonemap_halo.cpp have stripes that vary along y only, so the reduced samples are
exactly straight along x. These scenes check the base elsewhere: log10 illumination with a
piecewise-linear profile along x (ramps of 1 to 3 decades over 120 to 640 px, ridges and valleys
with gentle sides, two ramps at different slopes; positions and widths for a 1024-px image, scaled
with it), times one of

  stripes   +-0.1 decades, period 8 px along y (the test's texture), at widths 1024, 768 and 512;
  checker   a checkerboard of 6-px squares, +-0.08 decades, at widths 1280 and 640 (at 640 the
            squares are as large as the reduced cells, the worst case for aliasing);
  noise     Gaussian noise band-passed between sigma 1.5 and 4 px, 0.1 decades RMS (seeded), at widths
            900 and 1536.

Prints, per scene, the halo ratio trilateral / the same pipeline's bilateral base at the target
contrasts ln 5, 4 and ln 100 (the measure of the test: largest deviation of the column means of the
displayed log luminance from the level of a flat part within 200 px, scaled, of its ends, over the
plateau-to-plateau contrast), the trilateral halo itself and whether the bar of the test holds
(halo <= max(0.25 x bilateral, 0.005) at every contrast).

  /usr/bin/python3 scripts/halo_scenes.py [--build build] [--texture stripes|checker|noise]

Needs the standalone build's Python binding (build/python) and Debian's python3 with numpy and cv2.
"""
import argparse
import math
import os
import sys

import numpy as np

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CONTRASTS = (math.log(5), 4.0, math.log(100))

# (name, knots as (x offset from the centre, log10 illumination)), for a 1024-px image.
SCENES = [
    ("ramp 120 px, 1.5 dec", [(-60, -0.75), (60, 0.75)]),
    ("ramp 160 px, 1 dec", [(-80, -0.5), (80, 0.5)]),
    ("ramp 200 px, 2.5 dec", [(-100, -1.25), (100, 1.25)]),
    ("ramp 256 px, 2 dec", [(-128, -1.0), (128, 1.0)]),
    ("ramp 450 px, 3 dec", [(-225, -1.5), (225, 1.5)]),
    ("ramp 640 px, 3 dec", [(-320, -1.5), (320, 1.5)]),
    ("ridge 250 px sides", [(-400, -1.5), (-150, 1.5), (150, 1.5), (400, -1.5)]),
    ("ridge 300 px sides", [(-400, -1.5), (-100, 1.5), (100, 1.5), (400, -1.5)]),
    ("valley 200 px sides", [(-325, 1.0), (-125, -1.0), (125, -1.0), (325, 1.0)]),
    ("two ramps", [(-300, -1.5), (-100, 0.0), (100, 0.0), (250, 2.0)]),
]
WIDTHS = {"stripes": (1024, 768, 512), "checker": (1280, 640), "noise": (900, 1536)}


def reflectance(texture, width, height):
    if texture == "stripes":
        half = max(2, round(4.0 * width / 1024))
        rows = np.where((np.arange(height) // half) % 2 == 1, -0.1, 0.1)
        return np.tile(rows[:, None], (1, width)).astype(np.float32)
    if texture == "checker":
        q = max(2, round(6.0 * width / 1024))
        yy, xx = np.mgrid[0:height, 0:width]
        return np.where(((xx // q) + (yy // q)) % 2 == 1, 0.08, -0.08).astype(np.float32)
    # Band-pass noise: the base is meant to keep variations at its own scale (sigma_c_theta, 2% of
    # the width), so those are taken out; what is left is texture to any of the bases.
    import cv2
    rng = np.random.default_rng(11)
    n = rng.standard_normal((height, width)).astype(np.float32)
    r = cv2.GaussianBlur(n, (0, 0), 1.5) - cv2.GaussianBlur(n, (0, 0), 4.0)
    return ((r - r.mean()) * (0.1 / r.std())).astype(np.float32)


def base_layer(tri, cv, illumination, refl, base_filter):
    lin = np.power(10.0, illumination + refl).astype(np.float32)
    t = tri.createTonemapTrilateral()
    t.setBaseFilter(base_filter)
    t.process(cv.merge([lin, lin, lin]))
    return t.getBaseLayer()


def halo(illumination, knots, base, contrast):
    """The measure of test_tonemap_halo.cpp: flat parts before the first knot, after the last and
    between knots of equal level."""
    width, height = base.shape[1], base.shape[0]
    flat = np.sort(base.ravel())
    b_lo = flat[int(round(0.01 * (flat.size - 1)))]
    b_hi = flat[int(round(0.99 * (flat.size - 1)))]
    k = min(1.0, contrast / (math.log(10.0) * (b_hi - b_lo)))
    shown = k * (base - b_hi) + (illumination - base)
    cm = shown[height // 4: height - height // 4].mean(axis=0, dtype=np.float64)
    reach = round(200.0 * width / 1024)
    k2 = [(-1e9, knots[0][1])] + list(knots) + [(1e9, knots[-1][1])]
    worst, levels = 0.0, []
    for (xa, ya), (xb, yb) in zip(k2[:-1], k2[1:]):
        if ya != yb:
            continue
        x0, x1 = max(0, int(math.ceil(xa))), min(width - 1, int(math.floor(xb))) + 1
        if x1 <= x0:
            continue
        part = cm[x0:x1]
        level = np.sort(part)[part.size // 2]
        levels.append(level)
        xs = np.arange(x0, x1)
        near = ((x0 > 0) & (xs - x0 < reach)) | ((x1 < width) & (x1 - 1 - xs < reach))
        if near.any():
            worst = max(worst, float(np.max(np.abs(part[near] - level))))
    return worst / (max(levels) - min(levels))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build", default=os.path.join(REPO, "build"), help="standalone build folder")
    ap.add_argument("--texture", default="stripes", choices=sorted(WIDTHS))
    args = ap.parse_args()
    sys.path.insert(0, os.path.join(args.build, "python"))
    import cv2 as cv
    import opencv_trilateral as tri

    print("texture %s: halo ratio trilateral / bilateral base at ln 5, 4, ln 100; trilateral halo at ln 5; bar"
          % args.texture)
    failed = 0
    for width in WIDTHS[args.texture]:
        height = max(32, width // 10)
        u, c = width / 1024.0, width / 2 + 9 * width / 1024.0   # off the cells' grid
        refl = reflectance(args.texture, width, height)
        for name, rel in SCENES:
            knots = [(c + x * u, y) for x, y in rel]
            profile = np.interp(np.arange(width, dtype=np.float64), [k[0] for k in knots], [k[1] for k in knots])
            illumination = np.tile(profile, (height, 1)).astype(np.float32)
            tb = base_layer(tri, cv, illumination, refl, 0)
            bb = base_layer(tri, cv, illumination, refl, 1)
            ht = [halo(illumination, knots, tb, k) for k in CONTRASTS]
            hb = [halo(illumination, knots, bb, k) for k in CONTRASTS]
            ok = all(t <= max(0.25 * b, 0.005) for t, b in zip(ht, hb))
            failed += not ok
            print("  %4d  %-22s %s   %.4f   %s" % (width, name, " ".join("%5.2f" % (t / max(b, 1e-12))
                                                                     for t, b in zip(ht, hb)),
                                                ht[0], "met" if ok else "NOT met"))
    print("scenes not meeting the bar: %d" % failed)
    return 0


if __name__ == "__main__":
    sys.exit(main())
