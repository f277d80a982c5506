#!/usr/bin/env bash
# The sample apps' command-line contract: a mistake on the command line is one error line and the
# usage line, exit code 2; a file that cannot be read or written, or a malformed mesh, is one
# error line, exit code 1, found before the work starts and without allocating for counts the
# file cannot hold (the mesh cases run under a 1 GiB address-space limit). Part of the standalone
# tests (CTest: samples_command_line).
#
#   bash test/samples_command_line.sh BIN_DIR HDR_IMAGE
set -uo pipefail

bin=$1
hdr=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
passed=0

# expect CODE PATTERN [LINES] -- COMMAND...: the command exits with CODE, its stderr matches
# PATTERN (grep -E) and has LINES lines (default: 2 for code 2, 1 otherwise).
expect() {
    local code=$1 pattern=$2 lines
    shift 2
    if [ "$1" = "--" ]; then lines=$([ "$code" = 2 ] && echo 2 || echo 1); else lines=$1; shift; fi
    shift
    "$@" > "$work/out" 2> "$work/err"
    local got=$? n
    n=$(wc -l < "$work/err")
    if [ "$got" != "$code" ] || [ "$n" != "$lines" ] || { [ "$lines" != 0 ] && ! grep -Eq -- "$pattern" "$work/err"; }; then
        echo "FAIL: $* -> exit $got (expected $code), stderr ($n lines, expected $lines, pattern '$pattern'):"
        sed 's/^/    /' "$work/err"
        failures=$((failures + 1))
    else
        echo "ok: ${*//$work\//} -> exit $got${lines:+: }$(head -n 1 "$work/err")"
        passed=$((passed + 1))
    fi
}

filter=$bin/trilateral_filter
tonemap=$bin/trilateral_tonemap
mesh=$bin/trilateral_mesh

# An 8-bit image and a small mesh to work on.
"$tonemap" "$hdr" "$work/ldr.png" > /dev/null || { echo "cannot make the test image"; exit 1; }
{
    for y in 0 1 2 3; do for x in 0 1 2 3; do echo "v $x $y 0.0$((x * y % 3))"; done; done
    for y in 0 1 2; do for x in 1 2 3; do
        a=$((y * 4 + x)); echo "f $a $((a + 1)) $((a + 5))"; echo "f $a $((a + 5)) $((a + 4))"
    done; done
} > "$work/grid.obj"

echo "--- command-line mistakes: one line and the usage line, exit 2"
expect 2 "unknown option '--bogus'" -- "$filter" "$work/ldr.png" "$work/out.png" --bogus
expect 2 "unknown option '--sigmas=3'" -- "$filter" "$work/ldr.png" "$work/out.png" --sigmas=3
expect 2 "unexpected argument 'extra'" -- "$filter" "$work/ldr.png" "$work/out.png" extra
expect 2 "^error: --sigma must be > 0, got -1$" -- "$filter" "$work/ldr.png" "$work/out.png" --sigma=-1
expect 2 "^error: --sigma needs a value: --sigma=3$" -- "$filter" --sigma 3 "$work/ldr.png" "$work/out.png"
expect 2 "^error: --sigma needs a number, got 'abc'$" -- "$filter" "$work/ldr.png" "$work/out.png" --sigma=abc
expect 2 "^error: --beta must be in \(0, 1\], got 1.5$" -- "$filter" "$work/ldr.png" "$work/out.png" --beta=1.5
expect 2 "^error: --tuning must be 'noise' or 'paper', got 'fast'$" -- "$filter" "$work/ldr.png" "$work/out.png" --tuning=fast
expect 2 "no OUTPUT image" -- "$filter" "$work/ldr.png"
expect 2 "^error: --tile must be >= 0, got -2$" -- "$filter" "$work/ldr.png" "$work/out.png" --tile=-2
expect 2 "^error: --fast takes no value, or true/false; got 'yes'$" -- "$filter" "$work/ldr.png" "$work/out.png" --fast=yes
expect 2 "^error: --regions needs the untiled filter" -- "$filter" "$work/ldr.png" "$work/out.png" --tile=64 --regions="$work/r.png"
expect 2 "no image format for" -- "$filter" "$work/ldr.png" "$work/out.xyz"
expect 2 "^error: --gamma must be > 0, got 0$" -- "$tonemap" "$hdr" "$work/out.png" --gamma=0
expect 2 "^error: --crop needs X,Y,W,H as four integers" -- "$tonemap" "$hdr" "$work/out.png" --compare="$work/c.jpg" --crop=a,b,c,d
expect 2 "^error: --method must be 'trilateral', 'bilateral'" -- "$tonemap" "$hdr" "$work/out.png" --method=durand
expect 2 "^error: --panels: unknown method 'durand'" -- "$tonemap" "$hdr" "$work/out.png" --compare="$work/c.jpg" --panels=trilateral,durand
expect 2 "^error: --iterations must be >= -1, got -5$" -- "$mesh" "$work/grid.obj" "$work/out.obj" --iterations=-5
expect 2 "^error: --solver must be 'auto', 'closed' or 'least-squares', got 'qr'$" -- "$mesh" "$work/grid.obj" "$work/out.obj" --solver=qr
expect 2 "the mesh formats are .obj, .off and .ply" -- "$mesh" "$work/grid.obj" "$work/out.stl"

echo "--- an 8-bit image given to the tone mapper points to --exposures"
expect 2 "is not a high dynamic range image.*--exposures=LIST" 1 -- "$tonemap" "$work/ldr.png" "$work/out.png"

echo "--- outputs that cannot be written are found before the work: exit 1"
expect 1 "^error: cannot write the output $work/missing/out.png: No such file or directory$" -- \
    "$filter" "$work/ldr.png" "$work/missing/out.png"
expect 1 "^error: cannot write the output $work/missing/c.jpg" -- "$tonemap" "$hdr" "$work/out.png" --compare="$work/missing/c.jpg"
expect 1 "^error: cannot write the output $work/missing/out.obj" -- "$mesh" "$work/grid.obj" "$work/missing/out.obj"
grep -q "filtered in" "$work/out" && { echo "FAIL: the mesh was filtered before the output was checked"; failures=$((failures + 1)); }
[ -e "$work/out.png" ] && { echo "FAIL: a failed run left $work/out.png"; failures=$((failures + 1)); }

echo "--- malformed mesh files: one line, exit 1, no allocation for counts the file cannot hold"
printf 'ply\nformat binary_little_endian 1.0\nelement vertex 2000000000\nproperty float x\nproperty float y\nproperty float z\nelement face 10\nproperty list uchar int vertex_indices\nend_header\n\0\0\0\0' > "$work/huge.ply"
printf 'ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n' > "$work/truncated_header.ply"
{ printf 'ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list int int vertex_indices\nend_header\n'
  head -c 36 /dev/zero; printf '\xff\xff\xff\x7f'; head -c 12 /dev/zero; } > "$work/huge_face.ply"
printf 'ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1\n' > "$work/truncated_body.ply"
printf 'OFF\n900000000 900000000 0\n0 0 0\n' > "$work/huge.off"
printf 'OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n1000000000 0 1 2\n' > "$work/huge_face.off"
# A vertex split over two lines shifts OpenMesh's reads; a number too large fails its stream.
printf 'OFF\n3 2 0\n0 0 0\n1 0\n0\n0 1 0\n3 0 1 2\n3 0 1 1%080d\n' 0 > "$work/stream_fails.off"
printf 'OFF\n3 1 0\n0 0 0\n1 0 0\n0 one 0\n3 0 1 2\n' > "$work/word.off"
printf 'OFF\n# a comment\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n' > "$work/comment.off"
cp "$work/ldr.png" "$work/picture.obj"
cp "$work/ldr.png" "$work/picture.ply"
cp "$work/ldr.png" "$work/picture.off"
printf '# no vertices here\n' > "$work/empty.obj"
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99\n' > "$work/bad_index.obj"
# Files that crash, abort or hang OpenMesh's readers (found by fuzz/fuzz_mesh_reader.cpp).
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf /1 2 3\n' > "$work/corner.obj"
printf 'ply\nformat ascii 1.0\nproperty float x\nelement vertex 1\nend_header\n0\n' > "$work/property_first.ply"
printf 'ply\nformat ascii \x01\x02\nelement vertex 1\nproperty float x\nend_header\n0\n' > "$work/version.ply"
printf 'ply\nformat ascii 1.0\nelement vertex 2 0 property list uchar ints\nend_header\n0 0 0\n1 0 0\n' > "$work/run_on.ply"
(
    if grep -q __asan_init "$mesh"; then
        # A sanitized build (scripts/run_sanitized.sh): ASan reserves terabytes of address space
        # for its shadow memory, so ulimit -v would stop it at start; its allocator bounds every
        # allocation instead (a larger one aborts the run).
        export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}max_allocation_size_mb=1024"
    else
        ulimit -v 1048576
    fi
    expect 1 "huge.ply: the header declares 2000000000 vertex records, more than" -- "$mesh" "$work/huge.ply" "$work/out.obj"
    expect 1 "truncated_header.ply: the PLY header has no end_header" -- "$mesh" "$work/truncated_header.ply" "$work/out.obj"
    expect 1 "huge_face.ply: face 0 lists 2147483647 values, more than the rest of the file holds" -- "$mesh" "$work/huge_face.ply" "$work/out.obj"
    expect 1 "truncated_body.ply: the file ends inside face 0" -- "$mesh" "$work/truncated_body.ply" "$work/out.obj"
    expect 1 "huge.off: the header declares 900000000 vertices and 900000000 faces, more than" -- "$mesh" "$work/huge.off" "$work/out.obj"
    expect 1 "huge_face.off: face 0 lists '1000000000' corners" -- "$mesh" "$work/huge_face.off" "$work/out.obj"
    expect 1 "stream_fails.off: face 1 does not hold 3 readable vertex indices" -- "$mesh" "$work/stream_fails.off" "$work/out.obj"
    expect 1 "word.off: vertex 2 does not hold 3 readable numbers" -- "$mesh" "$work/word.off" "$work/out.obj"
    expect 1 "comment.off: the OFF header has no vertex, face and edge counts" -- "$mesh" "$work/comment.off" "$work/out.obj"
    expect 1 "picture.obj: not an OBJ file" -- "$mesh" "$work/picture.obj" "$work/out.obj"
    expect 1 "picture.ply: not a PLY file" -- "$mesh" "$work/picture.ply" "$work/out.obj"
    expect 1 "picture.off: not an OFF file" -- "$mesh" "$work/picture.off" "$work/out.obj"
    expect 1 "empty.obj: no vertices in the file" -- "$mesh" "$work/empty.obj" "$work/out.obj"
    expect 1 "corner.obj: line 4: a face corner '/1' that does not start with a vertex index" -- "$mesh" "$work/corner.obj" "$work/out.obj"
    expect 1 "property_first.ply: a property before any element" -- "$mesh" "$work/property_first.ply" "$work/out.obj"
    expect 1 "run_on.ply: the PLY header has a word too many \('0'\)" -- "$mesh" "$work/run_on.ply" "$work/out.obj"
    expect 1 "version.ply: the PLY header holds a line with control" -- "$mesh" "$work/version.ply" "$work/out.obj"
    # A library error (cv::Exception) reaches the user as the first line of its message.
    expect 1 "^error: faces: row 0 has vertex index 98" -- "$mesh" "$work/bad_index.obj" "$work/out.obj"
    echo "subshell $passed $failures" > "$work/counts"
)
read -r _ passed failures < "$work/counts"

echo "--- and a good run"
expect 0 "" 0 -- "$mesh" "$work/grid.obj" "$work/out.ply" --solver=closed
expect 0 "" 0 -- "$filter" "$work/ldr.png" "$work/out.png" --sigma=2
expect 0 "" 0 -- "$filter" "$work/ldr.png" "$work/out.png" --sigma=2 --fast --tile=128

echo "$passed passed, $failures failed"
[ "$failures" -eq 0 ]
