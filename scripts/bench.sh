#!/usr/bin/env bash
# The speed and memory figures of the image filter in README.md ("Speed"): trilateralFilter
# against cv::bilateralFilter with the same spatial sigma and window, timed in one process,
# 1024x768, sigma 4, 2 threads.
#  1. OpenCV's perf test in the contrib build (scripts/build_opencv_contrib.sh builds it):
#     RUNS runs of at most SAMPLES samples per case, with every ISA the CPU has, then with the
#     AVX2 kernels only (OPENCV_CPU_DISABLE); prints the ratio of medians of each run.
#  2. The standalone sample's --bench on the CC0 image of samples/data scaled to 1024x768, as
#     CV_32FC1, CV_32FC3 and CV_8UC1, at sigma 2, 4 and 16: time ratio and peak extra memory.
# Timings on a loaded machine vary by tens of percent; quote figures from a quiet one.
#
# Environment (optional): TRILATERAL_BUILD_DIR, the standalone build (default <repo>/build; built
# when missing); OPENCV_BUILD_DIR, the contrib build (default as in build_opencv_contrib.sh);
# RUNS (default 3), SAMPLES (default 15), THREADS (default 2).
set -euo pipefail

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
standalone=${TRILATERAL_BUILD_DIR:-$repo/build}
cache=${TRILATERAL_CACHE_DIR:-${XDG_CACHE_HOME:-$HOME/.cache}/opencv_trilateral}
contrib=${OPENCV_BUILD_DIR:-$cache/build}
runs=${RUNS:-3}
samples=${SAMPLES:-15}
threads=${THREADS:-2}
python=${PYTHON3:-/usr/bin/python3}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

perf=$contrib/bin/opencv_perf_trilateral
if [ -x "$perf" ]; then
    for isa in all avx2; do
        for run in $(seq "$runs"); do
            disable=""
            [ "$isa" = avx2 ] && disable=AVX512F,AVX512BW,AVX512DQ,AVX512VL,AVX512CD
            OPENCV_CPU_DISABLE=$disable "$perf" --perf_threads="$threads" --perf_force_samples="$samples" \
                --gtest_filter='*TrilateralVsBilateral*' --gtest_param_filter='(1024x768, *, 4)' \
                --gtest_output="xml:$tmp/perf-$isa-$run.xml" >"$tmp/perf-$isa-$run.log"
        done
    done
    "$python" - "$tmp" "$runs" <<'EOF'
import sys, xml.etree.ElementTree as ET
folder, runs = sys.argv[1], int(sys.argv[2])
for isa in ("all", "avx2"):
    ratios = {}
    for run in range(1, runs + 1):
        med = {}
        for case in ET.parse(f"{folder}/perf-{isa}-{run}.xml").iter("testcase"):
            stats = {p.get("name"): p.get("value") for p in case.iter("property")}
            if "median" in stats:
                med[(case.get("name").split("/")[0], case.get("value_param"))] = \
                    float(stats["median"]) / float(stats["frequency"])
        for (name, param), t in med.items():
            if name == "trilateralFilter" and ("bilateralFilter", param) in med:
                ratios.setdefault(param, []).append(t / med[("bilateralFilter", param)])
    print(f"perf test, {'every ISA' if isa == 'all' else 'AVX2 kernels only'}: trilateralFilter / cv::bilateralFilter per run")
    for param, r in sorted(ratios.items()):
        print(f"  {param}: " + ", ".join(f"{x:.2f}" for x in r) + f"  (range {min(r):.2f}-{max(r):.2f})")
EOF
else
    echo "no $perf: run scripts/build_opencv_contrib.sh for the perf-test figures" >&2
fi

if [ ! -x "$standalone/bin/trilateral_filter" ]; then
    cmake -S "$repo" -B "$standalone" -G Ninja -DCMAKE_BUILD_TYPE=Release
    cmake --build "$standalone" --target trilateral_filter
fi
# The test images: the CC0 HDR photograph tone mapped to 8 bits, 1024x768, in three types.
"$python" - "$repo/samples/data/studio_small_03_1k.hdr" "$tmp" <<'EOF'
import sys, cv2, numpy as np
hdr = cv2.imread(sys.argv[1], cv2.IMREAD_UNCHANGED)
ldr = np.clip((hdr * (0.25 / hdr[..., 1].mean())) ** (1 / 2.2), 0, 1)
img = cv2.resize(ldr, (1024, 768), interpolation=cv2.INTER_AREA).astype(np.float32)
cv2.imwrite(f"{sys.argv[2]}/c3.tif", img)
cv2.imwrite(f"{sys.argv[2]}/c1.tif", cv2.cvtColor(img, cv2.COLOR_BGR2GRAY))
cv2.imwrite(f"{sys.argv[2]}/u8.png", (255 * cv2.cvtColor(img, cv2.COLOR_BGR2GRAY)).round().astype(np.uint8))
EOF
for image in c1.tif c3.tif u8.png; do
    for sigma in 2 4 16; do
        echo "sample --bench, $image, sigma $sigma:"
        OPENCV_FOR_THREADS_NUM=$threads "$standalone/bin/trilateral_filter" "$tmp/$image" --bench \
            --sigma="$sigma" --repeat=5 | grep -E 'bench|ratio|peak'
    done
done
