#!/usr/bin/env bash
# The whole test suite: the standalone build against Debian's OpenCV and its tests (CTest: the
# accuracy tests, the Python binding's tests, the install into a temporary prefix with downstream
# builds by find_package, pkg-config, add_subdirectory and FetchContent, the sample apps' command
# lines, and the API reference with 0 doxygen warnings), then the module inside OpenCV's own build
# (accuracy tests, a short perf pass, the Python test; scripts/build_opencv_contrib.sh). Run
# scripts/install_deps.sh first on a new machine.
#
# Environment (optional): TRILATERAL_BUILD_DIR, the standalone build folder (default <repo>/build);
# JOBS, parallel jobs (default: the number of CPUs); TRILATERAL_SANITIZE=1 (CI sets it) adds the
# standalone suite under ASan/UBSan and the fuzz targets (scripts/run_sanitized.sh, with its
# variables); and those of build_opencv_contrib.sh.
set -euo pipefail

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${TRILATERAL_BUILD_DIR:-$repo/build}
jobs=${JOBS:-$(nproc)}

echo "=== Standalone build in $build ($(date +%T))"
cmake -S "$repo" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" -j "$jobs"

echo "=== Standalone tests ($(date +%T))"
# Each of these is registered only when its tools were found: on a machine set up by
# install_deps.sh all are, and a missing one is a failure here.
for t in python_binding install_downstream samples_command_line doc_warnings; do
    listed=$(ctest --test-dir "$build" -N -R "^$t\$")
    grep -q "Total Tests: 1" <<< "$listed" ||
        { echo "run_tests.sh: the standalone test '$t' is not registered (scripts/install_deps.sh?)" >&2; exit 1; }
done
ctest --test-dir "$build" --output-on-failure -j "$jobs"

if [ "${TRILATERAL_SANITIZE:-0}" = 1 ]; then
    JOBS=$jobs bash "$repo/scripts/run_sanitized.sh"
fi

JOBS=$jobs bash "$repo/scripts/build_opencv_contrib.sh"

echo "=== The whole test suite passed ($(date +%T))"
