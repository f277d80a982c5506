#!/usr/bin/env bash
# Builds modules/trilateral inside OpenCV's own build, as an opencv_contrib module
# (-DOPENCV_EXTRA_MODULES_PATH=<repo>/modules), and runs there the module's accuracy tests
# (opencv_test_trilateral), a short perf pass (opencv_perf_trilateral) and its Python test
# (cv2.trilateral, through OpenCV's modules/python/test/test.py). Exits non-zero on any failure.
#
# Debian's OpenCV packages ship no ts module, so OpenCV's test and perf framework only exists in
# a source build. The source is Debian's source package (apt-get source opencv; needs a deb-src
# entry, which scripts/install_deps.sh adds). Source and build live in a cache folder outside the
# repository and are reused by later runs; ccache makes rebuilds after a wipe cheap too.
#
# Environment (all optional):
#   TRILATERAL_CACHE_DIR   cache folder; default ${XDG_CACHE_HOME:-$HOME/.cache}/opencv_trilateral
#   OPENCV_SOURCE_DIR      an unpacked OpenCV 4.x source tree to use instead of the Debian download
#   OPENCV_BUILD_DIR       OpenCV's build folder; default $TRILATERAL_CACHE_DIR/build
#   PYTHON3                interpreter to build cv2 for (needs numpy); default /usr/bin/python3
#   JOBS                   parallel compile jobs; default: the number of CPUs
#   PERF_THREADS           threads of the perf pass; default 2, the setting of the speed bar
#   PERF_PARAM_FILTER      perf cases to run (--gtest_param_filter); default '(1024x768, *, 4)'
#   PERF_SAMPLES           most samples per perf case (--perf_force_samples); default 10
#   TRILATERAL_SHARED_DIR  evaluation data; default <repo>/../shared (tests that need it skip)
set -euo pipefail

die() { echo "build_opencv_contrib.sh: $*" >&2; exit 1; }
step() { echo; echo "=== $* ($(date +%T))"; }

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cache=${TRILATERAL_CACHE_DIR:-${XDG_CACHE_HOME:-$HOME/.cache}/opencv_trilateral}
build=${OPENCV_BUILD_DIR:-$cache/build}
python=${PYTHON3:-/usr/bin/python3}
jobs=${JOBS:-$(nproc)}
perf_threads=${PERF_THREADS:-2}
perf_filter=${PERF_PARAM_FILTER:-(1024x768, *, 4)}
perf_samples=${PERF_SAMPLES:-10}
# Passed on every configure: the build folder outlives clones of the repository.
shared=${TRILATERAL_SHARED_DIR:-$repo/../shared}

for tool in cmake ninja ccache; do
    command -v "$tool" >/dev/null || die "$tool not found (scripts/install_deps.sh installs it)"
done
"$python" -c 'import numpy' 2>/dev/null || die "$python cannot import numpy (python3-numpy); set PYTHON3"

mkdir -p "$cache"
# One run at a time per cache: a second one would rebuild under the first one's feet.
exec 9>"$cache/.lock"
flock -n 9 || { echo "waiting for another run using $cache ..."; flock 9; }

# --- OpenCV source -------------------------------------------------------------------------
if [ -n "${OPENCV_SOURCE_DIR:-}" ]; then
    src=$(cd "$OPENCV_SOURCE_DIR" && pwd)
else
    src=$cache/opencv-source
    if [ ! -f "$src/CMakeLists.txt" ]; then
        step "Fetching Debian's OpenCV source package into $src"
        command -v dpkg-source >/dev/null || die "dpkg-source not found (dpkg-dev; scripts/install_deps.sh)"
        tmp=$cache/download.$$
        rm -rf "$tmp" && mkdir -p "$tmp"
        (cd "$tmp" && apt-get source -q opencv) ||
            die "apt-get source opencv failed: is a deb-src entry configured (scripts/install_deps.sh)?"
        unpacked=$(find "$tmp" -mindepth 1 -maxdepth 1 -type d -name 'opencv-*' | head -n 1)
        [ -n "$unpacked" ] && [ -f "$unpacked/CMakeLists.txt" ] || die "no unpacked source in $tmp"
        # Moved into place only when complete, so that an interrupted download is not reused.
        rm -rf "$src" && mv "$unpacked" "$src" && rm -rf "$tmp"
    fi
fi
version_hpp=$src/modules/core/include/opencv2/core/version.hpp
[ -f "$version_hpp" ] || die "$src is not an OpenCV source tree"
version=$(awk '/#define CV_VERSION_(MAJOR|MINOR|REVISION) /{printf "%s%s", sep, $3; sep="."}' "$version_hpp")
[ "${version%%.*}" = 4 ] || die "OpenCV 4.x needed, $src is $version"
echo "OpenCV $version source: $src"

# --- Configure and build -------------------------------------------------------------------
if [ -f "$build/CMakeCache.txt" ] &&
   ! grep -qxF "CMAKE_HOME_DIRECTORY:INTERNAL=$src" "$build/CMakeCache.txt"; then
    echo "$build was configured for another source tree: starting it afresh"
    rm -rf "$build"
fi

step "Configuring OpenCV with the trilateral module in $build"
# Only the modules the targets need (OpenCV adds their dependencies); python_tests compiles
# nothing but writes opencv_python_tests.cfg, the list of Python test folders test.py reads.
# Debian's source package strips 3rdparty/, and OpenCV falls back to 3rdparty/ for any image
# library it does not find: the bundled ones are off, and the codecs are limited to what the
# tests read (PNG, JPEG, OpenEXR and the built-in HDR), from the system's -dev packages.
cmake -S "$src" -B "$build" -G Ninja \
    -DCMAKE_BUILD_TYPE=Release \
    -DENABLE_CCACHE=ON \
    -DOPENCV_EXTRA_MODULES_PATH="$repo/modules" \
    -DBUILD_LIST=core,imgproc,imgcodecs,photo,ts,python3,python_tests,trilateral \
    -DBUILD_TESTS=ON -DBUILD_PERF_TESTS=ON \
    -DBUILD_EXAMPLES=OFF -DBUILD_DOCS=OFF -DBUILD_JAVA=OFF -DBUILD_opencv_apps=OFF \
    -DPYTHON3_EXECUTABLE="$python" \
    -DWITH_QUIRC=OFF -DWITH_PROTOBUF=OFF -DWITH_ADE=OFF -DWITH_IPP=OFF -DWITH_ITT=OFF \
    -DBUILD_ZLIB=OFF -DBUILD_PNG=OFF -DBUILD_JPEG=OFF -DBUILD_TIFF=OFF -DBUILD_WEBP=OFF \
    -DBUILD_OPENEXR=OFF -DBUILD_OPENJPEG=OFF -DBUILD_JASPER=OFF \
    -DWITH_TIFF=OFF -DWITH_WEBP=OFF -DWITH_OPENJPEG=OFF -DWITH_JASPER=OFF \
    -DWITH_OPENCL=OFF -DWITH_VA=OFF -DWITH_VA_INTEL=OFF -DWITH_FFMPEG=OFF -DWITH_GSTREAMER=OFF \
    -DWITH_V4L=OFF -DWITH_1394=OFF -DWITH_GTK=OFF -DWITH_QT=OFF \
    -DTRILATERAL_SHARED_DIR="$shared"

step "Building opencv_test_trilateral opencv_perf_trilateral opencv_python3"
cmake --build "$build" --target opencv_test_trilateral opencv_perf_trilateral opencv_python3 -j "$jobs"

# --- Tests ---------------------------------------------------------------------------------
step "Accuracy tests"
"$build/bin/opencv_test_trilateral"

step "Perf pass: $perf_filter, $perf_threads threads, at most $perf_samples samples"
perf_xml=$build/perf_trilateral.xml
rm -f "$perf_xml" "$perf_xml.tonemap" "$perf_xml.mesh"
"$build/bin/opencv_perf_trilateral" --perf_threads="$perf_threads" --perf_force_samples="$perf_samples" \
    --gtest_filter='*TrilateralVsBilateral*' --gtest_param_filter="$perf_filter" \
    --gtest_output="xml:$perf_xml"
# Tone mapping of 1 MP: the trilateral tone mapper, the Durand-Dorsey bilateral baseline and
# OpenCV's Reinhard; the baseline takes seconds per run, so three samples.
"$build/bin/opencv_perf_trilateral" --perf_threads="$perf_threads" --perf_force_samples=3 \
    --gtest_filter='*Tonemap1MP*' --gtest_output="xml:$perf_xml.tonemap"
# Mesh denoising of a noisy torus (20k, 100k and 500k triangles), closed form and least squares,
# and of a mesh of two parts at scales a thousand times apart.
"$build/bin/opencv_perf_trilateral" --perf_threads="$perf_threads" --perf_force_samples=3 \
    --gtest_filter='*TrilateralMesh*' --gtest_output="xml:$perf_xml.mesh"
# The figures to quote: ratios of medians measured in this one process.
"$python" - "$perf_xml" "$perf_xml.tonemap" "$perf_xml.mesh" <<'EOF'
import sys, xml.etree.ElementTree as ET
def medians(path):
    out = {}
    for case in ET.parse(path).iter('testcase'):
        stats = {p.get('name'): p.get('value') for p in case.iter('property')}
        if 'median' in stats:
            out[(case.get('name').split('/')[0], case.get('value_param'))] = \
                1e3 * float(stats['median']) / float(stats['frequency'])
    return out
filters = medians(sys.argv[1])
params = sorted({p for (n, p) in filters
                 if ('trilateralFilter', p) in filters and ('bilateralFilter', p) in filters})
if not params:
    sys.exit('no trilateralFilter/bilateralFilter pair in ' + sys.argv[1])
print('%-26s %14s %14s %8s' % ('size, type, sigma', 'trilateral ms', 'bilateral ms', 'ratio'))
for p in params:
    tri, bil = filters[('trilateralFilter', p)], filters[('bilateralFilter', p)]
    print('%-26s %14.1f %14.1f %8.2f' % (p, tri, bil, tri / bil))
tone = {p: ms for (n, p), ms in medians(sys.argv[2]).items()}
if 'TONEMAP_TRILATERAL' not in tone:
    sys.exit('no tone-mapping perf result in ' + sys.argv[2])
print('\n1 MP CV_32FC3 tone mapping: ms, and trilateral / method')
for p, ms in sorted(tone.items()):
    print('%-28s %10.1f %8.2f' % (p, ms, tone['TONEMAP_TRILATERAL'] / ms))
mesh = {p: ms for (n, p), ms in medians(sys.argv[3]).items()}
if not mesh:
    sys.exit('no mesh perf result in ' + sys.argv[3])
print('\nmesh denoising, noisy torus: (triangles, solver) ms')
for p, ms in sorted(mesh.items()):
    print('%-28s %10.1f' % (p, ms))
EOF

step "Python test (cv2.trilateral)"
cfg=$build/opencv_python_tests.cfg
[ -f "$cfg" ] || die "$cfg is missing: the Python test locations were not generated"
grep -q 'trilateral/misc/python/test' "$cfg" || die "$cfg does not list the trilateral module's Python tests"
log=$build/python_test_trilateral.log
# test.py reads opencv_python_tests.cfg from the current folder; the loader puts this build's
# cv2 before any installed one.
(cd "$build" &&
    PYTHONPATH="$build/python_loader${PYTHONPATH:+:$PYTHONPATH}" OPENCV_PYTEST_FILTER='test_trilateral*' \
    "$python" "$src/modules/python/test/test.py" --repo "$src" -v) 2>&1 | tee "$log"
grep -Eq '^Ran [1-9][0-9]* tests?' "$log" || die "the Python test did not run"

step "OpenCV build: all passed"
