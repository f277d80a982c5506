#!/usr/bin/env bash
# The standalone suite under AddressSanitizer and UndefinedBehaviorSanitizer: builds the module,
# the samples, the tests and the libFuzzer targets of fuzz/ with clang-14 in a build folder of its
# own, runs every CTest test (the fuzz targets over their seed corpora included), then fuzzes each
# target for a bounded time. Any sanitizer report fails the run: UBSan does not recover, ASan
# checks leaks; there are no suppressions. scripts/run_tests.sh runs this when TRILATERAL_SANITIZE=1.
#
# Environment (optional): TRILATERAL_SANITIZE_BUILD_DIR, the build folder (default
# <repo>/build-sanitize); TRILATERAL_FUZZ_SECONDS, the most seconds of fuzzing per target
# (default 20; 0 only runs the seed corpora); TRILATERAL_FUZZ_SEED, libFuzzer's seed (default 1;
# 0 draws one); JOBS, parallel jobs (default: the number of CPUs).
#
# By default the fuzzing starts the same way every time: seed 1, a fresh scratch corpus and a fixed
# number of runs per target (about 20 s each on a 2-core machine). It is not a fixed sequence:
# libFuzzer steers by hit counts, which the split of parallel loops changes from run to run, so
# two runs drift apart after a few thousand executions and one may find what the other did not.
# A fault found here prints its input in base64, so that the log alone reproduces it. To search
# for new faults, draw seeds and fuzz longer:
#   TRILATERAL_FUZZ_SEED=0 TRILATERAL_FUZZ_SECONDS=600 TRILATERAL_FUZZ_RUNS=-1 scripts/run_sanitized.sh
# and add what it finds to fuzz/corpus/<target>/ once fixed.
set -euo pipefail

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${TRILATERAL_SANITIZE_BUILD_DIR:-$repo/build-sanitize}
fuzz_seconds=${TRILATERAL_FUZZ_SECONDS:-20}
fuzz_seed=${TRILATERAL_FUZZ_SEED:-1}
# Runs per target (-1: until the time is up).
declare -A fuzz_runs=([fuzz_trilateral_filter]=1500 [fuzz_tonemap]=1400 [fuzz_mesh_filter]=30000 [fuzz_mesh_reader]=7000)
jobs=${JOBS:-$(nproc)}

sanitize="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
echo "=== Sanitized build in $build ($(date +%T))"
cmake -S "$repo" -B "$build" -G Ninja \
    -DCMAKE_CXX_COMPILER=clang++-14 \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -gline-tables-only" \
    -DCMAKE_CXX_FLAGS="$sanitize -fsanitize=fuzzer-no-link" \
    -DCMAKE_EXE_LINKER_FLAGS="$sanitize" -DCMAKE_SHARED_LINKER_FLAGS="$sanitize" \
    -DTRILATERAL_BUILD_FUZZERS=ON -DOPENCV_TRILATERAL_BUILD_PYTHON=OFF
cmake --build "$build" -j "$jobs"

# abort_on_error: a report ends the process with a signal that CTest and libFuzzer count as a
# failure; the symbolizer names the lines in the reports.
export ASAN_OPTIONS=abort_on_error=1:detect_leaks=1:check_initialization_order=1:strict_init_order=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export ASAN_SYMBOLIZER_PATH=${ASAN_SYMBOLIZER_PATH:-$(command -v llvm-symbolizer-14 || command -v llvm-symbolizer || true)}

echo "=== Sanitized tests ($(date +%T))"
# Not here, with reasons: the Python binding (not built: a sanitized extension module needs the
# sanitizer runtimes preloaded into python3, whose own allocations then report as leaks), the
# install and downstream builds (they test packaging, and build their programs with the default
# compiler and no sanitizer flags, which cannot link a sanitized library), and the doxygen check
# (no code runs). The plain build of run_tests.sh runs all three.
ctest --test-dir "$build" --output-on-failure -j "$jobs" -E '^(install_downstream|doc_warnings)$'

if [ "$fuzz_seconds" -gt 0 ]; then
    for target in fuzz_trilateral_filter fuzz_tonemap fuzz_mesh_filter fuzz_mesh_reader; do
        [ -x "$build/bin/$target" ] || { echo "=== $target not built (OpenMesh missing?)"; continue; }
        runs=${TRILATERAL_FUZZ_RUNS:-${fuzz_runs[$target]}}
        echo "=== Fuzzing $target: seed $fuzz_seed, $runs runs, at most ${fuzz_seconds} s ($(date +%T))"
        # New inputs go to a scratch corpus in the build folder, emptied first so that a run does
        # not depend on the last one; the repo's seeds are read only.
        work="$build/fuzz/corpus/$target"
        artifacts="$build/fuzz/artifacts"
        rm -rf "$work" "$artifacts/$target-"*
        mkdir -p "$work" "$artifacts"
        # -rss_limit_mb and -timeout turn a memory blow-up or a hang into a finding; the targets
        # bound their input sizes so that valid inputs stay far below both.
        log="$build/fuzz/$target.log"
        status=0
        "$build/bin/$target" -seed="$fuzz_seed" -runs="$runs" -max_total_time="$fuzz_seconds" -rss_limit_mb=2048 -timeout=30 \
            -max_len=65536 -print_final_stats=1 -artifact_prefix="$artifacts/$target-" \
            "$work" "$repo/fuzz/corpus/$target" >"$log" 2>&1 || status=$?
        grep -E '^(#[0-9]+ +DONE|INFO: seed corpus|stat::number_of_executed_units|SUMMARY)' "$log" || true
        if [ "$status" -ne 0 ]; then
            echo "=== $target found a fault (exit $status); input in $artifacts, log in $log" >&2
            tail -n 60 "$log" >&2
            # The input itself: the build folder of a CI run is gone when its log is read.
            # base64 -d > IN, then TRILATERAL_FUZZ_VERBOSE=1 build-sanitize/bin/TARGET IN.
            for a in "$artifacts/$target-"*; do
                [ -f "$a" ] && { echo "=== $(basename "$a"), base64:" >&2; base64 "$a" >&2; }
            done
            exit 1
        fi
    done
fi
echo "=== Sanitized suite passed ($(date +%T))"
