#!/usr/bin/env bash
# CI: the static build (-DBUILD_SHARED_LIBS=OFF): libglance.a and libglance_gl.a, a program that
# needs no libglance.so, and the installed-consumer check (CMake and pkg-config --static) against
# the archives.
#   packaging/check-static.sh BUILD_DIR
set -euo pipefail
mkdir -p "$1"
build=$(realpath "$1") src=$(cd "$(dirname "$0")/.." && pwd) # absolute: the consumer resolves paths elsewhere
fail() { echo "check-static: $*" >&2; exit 1; }
cmake -S "$src" -B "$build" -DBUILD_SHARED_LIBS=OFF -DGLANCE_WERROR=ON -DGLANCE_BUILD_TESTS=OFF -DGLANCE_BUILD_BENCH=OFF -DGLANCE_PYTHON=OFF >/dev/null
cmake --build "$build" -j2 >/dev/null
[ -f "$build/libglance.a" ] && [ -f "$build/libglance_gl.a" ] || fail "no static archives"
if ldd "$build/glance" | grep -q libglance; then fail "the static program loads a libglance shared library"; fi
"$build/glance" render sphere --size 16x16 --spp 1 -q -o "$build/static-sphere.png"
[ -s "$build/static-sphere.png" ] || fail "no image from the static program"
cmake -DBUILD_DIR="$build" -DCONSUMER_DIR="$src/tests/install/consumer" -DWORK_DIR="$build/install-check" \
  -DGENERATOR="Unix Makefiles" -DCXX=c++ -DSTATIC=ON -P "$src/tests/install/check_install.cmake"
echo "check-static: libglance.a, libglance_gl.a, the program and both consumers work"
