#!/usr/bin/env bash
# Installs the Debian (bookworm) packages that both builds, the tests and the samples need, and
# a deb-src entry for Debian's archive so that scripts/build_opencv_contrib.sh can fetch OpenCV's
# source with apt-get source. Idempotent: when everything is there it changes nothing and needs
# no network. Runs as root, or as a user with sudo; never asks questions.
set -euo pipefail

packages=(
    # toolchain
    build-essential cmake ninja-build ccache pkg-config dpkg-dev
    # the standalone build, its tests and the samples
    libopencv-dev libopencv-contrib-dev libgtest-dev libopenmesh-dev
    # the standalone Python binding (pybind11, for Debian's python3 with numpy and cv2)
    pybind11-dev
    # the API reference (doxygen doc/Doxyfile): doxygen, and bibtex (texlive-base's configuration
    # included) for the citations; no graphviz, the class diagrams are doxygen's own
    doxygen texlive-binaries texlive-base
    # the build inside OpenCV: cv2 for Debian's python3, and the image codecs the tests read
    python3 python3-dev python3-numpy zlib1g-dev libpng-dev libjpeg-dev libopenexr-dev
    # the standalone Python binding's tests, and the evaluation tools in ../shared/tools (and
    # scripts/eval_tonemap.py), run on Debian's python3 with numpy, cv2 and scipy
    python3-opencv python3-scipy
    # the sanitized suite and the fuzz targets (scripts/run_sanitized.sh): clang, its ASan, UBSan
    # and libFuzzer runtimes (libclang-rt-14-dev), and llvm-symbolizer for readable reports
    clang-14 libclang-rt-14-dev llvm-14
    # the OpenCL path's test on a CPU device: the ICD loader, PoCL's CPU driver, and clinfo to
    # list the devices
    ocl-icd-libopencl1 pocl-opencl-icd clinfo
    # the plots of doc/fast_mode.md (scripts/plot_speed.py)
    python3-matplotlib
)

if [ "$(id -u)" -eq 0 ]; then
    as_root() { "$@"; }
elif command -v sudo >/dev/null; then
    as_root() { sudo "$@"; }
else
    echo "install_deps.sh: needs root or sudo to install packages" >&2
    exit 1
fi
apt_get() { as_root env DEBIAN_FRONTEND=noninteractive apt-get -q -y -o Dpkg::Use-Pty=0 "$@"; }

missing=()
for p in "${packages[@]}"; do
    [ "$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null)" = "install ok installed" ] || missing+=("$p")
done

etc=/etc/apt
# Not 'apt-cache ... | grep -q': grep would stop reading early, apt-cache would die of SIGPIPE,
# and with pipefail the check would fail although the package is known.
opencv_source_known() { [ -n "$(apt-cache showsrc opencv 2>/dev/null | sed -n '/^Package: opencv$/p')" ]; }

# Whether a deb-src entry for a Debian archive is configured (one-line or deb822 format).
has_debian_deb_src() {
    grep -Eqs '^[[:space:]]*deb-src[[:space:]].*debian' "$etc/sources.list" "$etc"/sources.list.d/*.list && return 0
    local f
    for f in "$etc"/sources.list.d/*.sources; do
        [ -f "$f" ] && awk -v RS= '/(^|\n)[[:space:]]*Types:[^\n]*deb-src/ && /debian/ { found = 1 }
                                  END { exit !found }' "$f" && return 0
    done
    return 1
}

# A deb-src twin of each Debian "deb" entry. Debian 12 keeps its archive in the deb822 file
# debian.sources; older installations and some images use the one-line sources.list.
add_debian_deb_src() {
    local codename
    codename=$(. /etc/os-release && echo "${VERSION_CODENAME:-bookworm}")
    if [ -f "$etc/sources.list.d/debian.sources" ]; then
        sed -E 's/^Types:.*/Types: deb-src/' "$etc/sources.list.d/debian.sources" |
            as_root tee "$etc/sources.list.d/opencv-trilateral-deb-src.sources" >/dev/null
    elif grep -Eqs "^[[:space:]]*deb[[:space:]].*[[:space:]]$codename[[:space:]]" "$etc/sources.list"; then
        sed -nE "s/^[[:space:]]*deb([[:space:]].*[[:space:]]$codename(-updates|-security|\/updates)?[[:space:]])/deb-src\1/p" \
            "$etc/sources.list" |
            as_root tee "$etc/sources.list.d/opencv-trilateral-deb-src.list" >/dev/null
    else
        echo "install_deps.sh: found no Debian $codename entry in $etc to add a deb-src entry for" >&2
        exit 1
    fi
}

update=0
if ! opencv_source_known; then
    if ! has_debian_deb_src; then
        echo "Adding a deb-src entry for Debian's archive"
        add_debian_deb_src
    fi
    update=1
fi
[ ${#missing[@]} -eq 0 ] || update=1

if [ "$update" -eq 1 ]; then
    apt_get update
fi
if [ ${#missing[@]} -gt 0 ]; then
    echo "Installing: ${missing[*]}"
    apt_get install --no-install-recommends "${missing[@]}"
else
    echo "All ${#packages[@]} packages are installed"
fi
opencv_source_known || {
    echo "install_deps.sh: apt still knows no source package 'opencv' (deb-src entry?)" >&2
    exit 1
}
