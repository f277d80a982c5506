#!/usr/bin/env bash
# The fast mode's table in doc/fast_mode.md: for every HDR image of the evaluation set, at sigma
# 4, 8 and 16, the PSNR of the fast result against the exact one on the log10 luminance (peak:
# the range of the exact result), the PSNR of the unfiltered input against the exact result (what
# doing nothing scores), the share of the exact filter's change that the fast mode misses, and the
# speed-ups over the exact filter and over cv::bilateralFilter with the same sigma and window,
# measured in one process (trilateral_bench accuracy). The constants of the fast mode were chosen
# on the images marked "tuning"; the others were not looked at before the table was made.
#
#   bash scripts/fast_mode_table.sh [BUILD_DIR] [REPEAT]      (default: build, 3)
set -euo pipefail

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:-$repo/build}
repeat=${2:-3}
data=${TRILATERAL_SHARED_DIR:-$repo/../shared}/data/hdr
bench=$build/bin/trilateral_bench
[ -x "$bench" ] || { echo "fast_mode_table.sh: $bench not found (build first)" >&2; exit 1; }
[ -d "$data" ] || { echo "fast_mode_table.sh: no evaluation data in $data" >&2; exit 1; }

tuning=" memorial_o876.hdr openexr_Desk.exr polyhaven_forest_slope_1k.hdr openexr_StillLife.exr \
polyhaven_adams_place_bridge_1k.hdr polyhaven_st_fagans_interior_1k.hdr probe_grace_256x128.hdr "

echo "| image | set | sigma | PSNR fast vs exact (dB) | PSNR input vs exact (dB) | missed | speed-up vs exact | vs bilateral |"
echo "|---|---|---|---|---|---|---|---|"
results=$(mktemp)
trap 'rm -f "$results"' EXIT
for path in "$data"/*.hdr "$data"/*.exr; do
    name=$(basename "$path")
    case "$tuning" in *" $name "*) set=tuning ;; *) set=held-out ;; esac
    for sigma in 4 8 16; do
        line=$("$bench" accuracy "$path" --sigma=$sigma --repeat="$repeat")
        get() { sed -n "s/.* $1=\([^ ]*\).*/\1/p" <<< "$line"; }
        echo "$set $(get psnr_fast) $(get speedup_vs_exact) $(get speedup_vs_bilateral) $sigma" >> "$results"
        echo "| $name | $set | $sigma | $(get psnr_fast) | $(get psnr_input) | $(get missed) | $(get speedup_vs_exact) | $(get speedup_vs_bilateral) |"
    done
done
echo
awk '{ all = (NR == 1 || $2 < all) ? $2 : all;
       if ($1 == "held-out") held = (held == "" || $2 < held) ? $2 : held;
       if ($5 == 8) { e = (e == "" || $3 < e) ? $3 : e; b = (b == "" || $4 < b) ? $4 : b } }
     END { printf "lowest PSNR: %s dB over all images, %s dB over the held-out ones; at sigma 8 the lowest speed-up is %s over the exact filter and %s over cv::bilateralFilter\n", all, held, e, b }' "$results"
echo "(median of $repeat runs per figure; $(nproc) CPUs)"
