#!/usr/bin/env bash
# Builds the API reference and tutorials (doc/Doxyfile) and fails on any doxygen warning:
# undocumented public names, broken @ref/@cite, missing pictures, bad markup. Needs doxygen and
# bibtex (scripts/install_deps.sh). Part of the standalone tests (CTest: doc_warnings).
#
#   bash scripts/check_docs.sh [OUTPUT_FOLDER]     (default: a temporary folder, removed after)
set -euo pipefail

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
for tool in doxygen bibtex; do
    command -v "$tool" >/dev/null || { echo "check_docs.sh: $tool not found (scripts/install_deps.sh installs it)" >&2; exit 1; }
done
if [ $# -gt 0 ]; then
    out=$1
    mkdir -p "$out"
else
    out=$(mktemp -d)
    trap 'rm -rf "$out"' EXIT
fi
out=$(cd "$out" && pwd)
log=$out/doxygen-warnings.txt
# The Doxyfile with the output folder and the warning log replaced (later lines win).
(cd "$repo" && { cat doc/Doxyfile; echo "OUTPUT_DIRECTORY = $out"; echo "WARN_LOGFILE = $log"; } | doxygen -)
[ -f "$out/doc/index.html" ] || { echo "check_docs.sh: doxygen wrote no $out/doc/index.html" >&2; exit 1; }
for page in tutorial_trilateral_filter tutorial_trilateral_tonemap tutorial_trilateral_mesh; do
    [ -f "$out/doc/$page.html" ] || { echo "check_docs.sh: no page $page.html" >&2; exit 1; }
done
for picture in filter_before_after.jpg tonemap_compare.jpg tonemap_halo_desk.jpg tonemap_halo_lamp.jpg; do
    [ -f "$out/doc/$picture" ] || { echo "check_docs.sh: the picture $picture is not in the HTML" >&2; exit 1; }
done
if [ -s "$log" ]; then
    echo "check_docs.sh: $(wc -l < "$log") doxygen warning(s):" >&2
    cat "$log" >&2
    exit 1
fi
echo "check_docs.sh: API reference built with 0 warnings ($(ls "$out/doc" | wc -l) files)"
