#!/usr/bin/env bash
# Installs the standalone build into a temporary prefix and builds and runs a tiny downstream
# program against it with CMake (find_package) and with pkg-config, imports the Python package
# and runs an installed sample from the prefix; then builds the program with the module embedded
# by add_subdirectory and by FetchContent. Part of the standalone tests (CTest: install_downstream).
#
#   bash test/downstream/run.sh BUILD_DIR [PYTHON]
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo=$(cd "$here/../.." && pwd)
build=$(cd "$1" && pwd)
python=${2:-}
work=$build/downstream-test
rm -rf "$work" && mkdir -p "$work"
prefix=$work/prefix
fail() { echo "install_downstream: $*" >&2; exit 1; }
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)

echo "--- cmake --install into $prefix"
cmake --install "$build" --prefix "$prefix" > "$work/install.log"
libdir=$(sed -n 's/^CMAKE_INSTALL_LIBDIR:PATH=//p' "$build/CMakeCache.txt")
lib=$(ls "$prefix/$libdir"/libopencv_trilateral.so.*.*.* 2>/dev/null | head -n 1)
[ -n "$lib" ] || fail "no libopencv_trilateral.so.X.Y.Z in $prefix/$libdir"
soname=$(readelf -d "$lib" | sed -n 's/.*SONAME.*\[\(.*\)\]/\1/p')
echo "$lib, soname $soname"
[ -L "$prefix/$libdir/$soname" ] || fail "no $soname link in $prefix/$libdir"
for f in "include/opencv4/opencv2/trilateral.hpp" "$libdir/cmake/opencv_trilateral/opencv_trilateralConfig.cmake" \
         "$libdir/pkgconfig/opencv_trilateral.pc" bin/trilateral_filter; do
    [ -e "$prefix/$f" ] || fail "$f was not installed"
done

echo "--- find_package(opencv_trilateral CONFIG)"
cmake -S "$here" -B "$work/package" -G Ninja -DCMAKE_BUILD_TYPE=Release -DTRILATERAL_MODE=package \
      -DCMAKE_PREFIX_PATH="$prefix" "${launcher[@]}" > "$work/package.log" || { cat "$work/package.log"; fail "configure failed"; }
grep "opencv_trilateral .* from $prefix" "$work/package.log" || fail "the package was not found in $prefix"
cmake --build "$work/package" > "$work/package-build.log" || { cat "$work/package-build.log"; fail "build failed"; }
"$work/package/downstream"

echo "--- pkg-config opencv_trilateral"
export PKG_CONFIG_PATH="$prefix/$libdir/pkgconfig"
echo "pkg-config --modversion: $(pkg-config --modversion opencv_trilateral); --cflags: $(pkg-config --cflags-only-I opencv_trilateral | tr ' ' '\n' | grep "$prefix" || true)"
c++ -std=c++17 -O1 "$here/main.cpp" -o "$work/downstream-pkgconfig" $(pkg-config --cflags --libs opencv_trilateral)
LD_LIBRARY_PATH="$prefix/$libdir" "$work/downstream-pkgconfig"

echo "--- installed sample"
"$prefix/bin/trilateral_filter" --help > /dev/null || fail "the installed trilateral_filter does not run"
# Not 'ldd | grep -q': grep stops early, ldd dies of SIGPIPE and pipefail fails the check.
loaded=$(ldd "$prefix/bin/trilateral_filter")
grep -q "libopencv_trilateral.* => $prefix/" <<< "$loaded" ||
    fail "the installed trilateral_filter does not load the installed library"

if [ -n "$python" ]; then
    echo "--- Python package from the prefix"
    pydir=$(sed -n 's/^OPENCV_TRILATERAL_PYTHON_INSTALL_DIR:STRING=//p' "$build/CMakeCache.txt")
    PYTHONPATH="$prefix/$pydir" "$python" - "$prefix" <<'PY'
import sys, numpy as np, cv2, opencv_trilateral as tri
prefix = sys.argv[1]
assert tri.__file__.startswith(prefix), tri.__file__
out = tri.trilateralFilter(np.linspace(0, 1, 100).reshape(1, -1), 4.0)
assert np.abs(out - np.linspace(0, 1, 100)).max() < 1e-12
print('import opencv_trilateral from <prefix>' + tri.__file__[len(prefix):])
PY
fi

echo "--- add_subdirectory(modules/trilateral) from a project without a VERSION"
cmake -S "$here" -B "$work/subdirectory" -G Ninja -DCMAKE_BUILD_TYPE=Release -DTRILATERAL_MODE=subdirectory \
      -DTRILATERAL_SOURCE="$repo" "${launcher[@]}" > "$work/subdirectory.log" || { cat "$work/subdirectory.log"; fail "configure failed"; }
cmake --build "$work/subdirectory" > "$work/subdirectory-build.log" || { cat "$work/subdirectory-build.log"; fail "build failed"; }
"$work/subdirectory/downstream"

echo "--- FetchContent of the repository"
cmake -S "$here" -B "$work/fetchcontent" -G Ninja -DCMAKE_BUILD_TYPE=Release -DTRILATERAL_MODE=fetchcontent \
      -DFETCHCONTENT_SOURCE_DIR_OPENCV_TRILATERAL="$repo" "${launcher[@]}" > "$work/fetchcontent.log" ||
    { cat "$work/fetchcontent.log"; fail "configure failed"; }
cmake --build "$work/fetchcontent" > "$work/fetchcontent-build.log" || { cat "$work/fetchcontent-build.log"; fail "build failed"; }
"$work/fetchcontent/downstream"
echo "install_downstream: all passed"
