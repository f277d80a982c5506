#!/usr/bin/python3
"""Regenerates the TMQI table of the README's tone-mapping section.

Tone maps every HDR image of ../shared/data/hdr that TMQI can score with build/bin/trilateral_tonemap
(default parameters) for each method -- trilateral, the same pipeline with the bilateral base
(--method=bilateral), and OpenCV's tone mappers that the sample offers (drago, reinhard, mantiuk,
linear) -- scores each result with ../shared/tools/tmqi.py, and prints a Markdown table with the
mean over all images and over the two halves (the first half was the one looked at while choosing
constants, the second was not).

  /usr/bin/python3 scripts/eval_tonemap.py [--build build] [--shared ../shared] [--methods a,b,...]
                                           [--digits 4]

Needs Debian's python3 with numpy, cv2 and scipy (scripts/install_deps.sh installs them). Exits
with a message, and status 0, when the evaluation data is absent.
"""
import argparse
import os
import subprocess
import sys
import tempfile

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
# The two probes (256x128) are too small for TMQI's five scales.
TOO_SMALL = ("probe_",)
# Images looked at while choosing constants; the others were only scored at the end.
TUNING_HALF = ("openexr_Desk", "openexr_StillLife", "polyhaven_adams_place_bridge_1k",
               "polyhaven_forest_slope_1k", "polyhaven_studio_small_03_1k")
METHODS = ("trilateral", "bilateral", "drago", "reinhard", "mantiuk", "linear")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build", default=os.path.join(REPO, "build"), help="standalone build folder")
    ap.add_argument("--shared", default=os.path.join(os.path.dirname(REPO), "shared"),
                    help="folder with data/hdr and tools/tmqi.py")
    ap.add_argument("--methods", default=",".join(METHODS), help="comma-separated methods of the sample")
    ap.add_argument("--digits", type=int, default=4,
                    help="decimals of the means (more to compare two versions closer than 1e-4)")
    args = ap.parse_args()

    hdr_dir = os.path.join(args.shared, "data", "hdr")
    tmqi = os.path.join(args.shared, "tools", "tmqi.py")
    if not (os.path.isdir(hdr_dir) and os.path.isfile(tmqi)):
        print("eval_tonemap: %s or %s not found; nothing to evaluate" % (hdr_dir, tmqi))
        return 0
    sample = os.path.join(args.build, "bin", "trilateral_tonemap")
    if not os.path.isfile(sample):
        print("eval_tonemap: %s not found; build the project first (README)" % sample, file=sys.stderr)
        return 1
    images = sorted(f for f in os.listdir(hdr_dir)
                    if f.lower().endswith((".hdr", ".exr")) and not f.startswith(TOO_SMALL))
    methods = [m for m in args.methods.split(",") if m]

    scores = {}
    with tempfile.TemporaryDirectory() as tmp:
        for image in images:
            for method in methods:
                out = os.path.join(tmp, "out.png")
                subprocess.run([sample, os.path.join(hdr_dir, image), out, "--method=" + method],
                               check=True, stdout=subprocess.DEVNULL)
                q = subprocess.run([sys.executable, tmqi, os.path.join(hdr_dir, image), out],
                                   check=True, capture_output=True, text=True).stdout.split()[0]
                scores[(image, method)] = float(q)

    def mean(names, method):
        return sum(scores[(n, method)] for n in names) / len(names)

    print("| image | " + " | ".join(methods) + " |")
    print("|---|" + "---:|" * len(methods))
    for image in images:
        stem = os.path.splitext(image)[0]
        mark = " (tuning half)" if stem in TUNING_HALF else ""
        print("| %s%s | " % (stem, mark) + " | ".join("%.4f" % scores[(image, m)] for m in methods) + " |")
    tuning = [i for i in images if os.path.splitext(i)[0] in TUNING_HALF]
    untouched = [i for i in images if i not in tuning]
    for label, names in (("mean, all %d" % len(images), images),
                         ("mean, tuning half (%d)" % len(tuning), tuning),
                         ("mean, untouched half (%d)" % len(untouched), untouched)):
        if names:
            print("| **%s** | " % label + " | ".join("%.*f" % (args.digits, mean(names, m)) for m in methods) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
