#!/usr/bin/env bash
# CI: installs the Debian package built by `cpack -G DEB` (README, "Debian package"), checks the
# installed program, man page, completion and library (a consumer built with CMake and with
# pkg-config against /usr), that nothing has a RUNPATH, then removes the package and checks that
# it is gone.
#   packaging/check-deb.sh BUILD_DIR
set -euo pipefail
build=$1 src=$(cd "$(dirname "$0")/.." && pwd)
deb=$(realpath "$(ls "$build"/glance_*_amd64.deb | head -1)")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export DEBIAN_FRONTEND=noninteractive
apt-get install -y -qq "$deb" >/dev/null
fail() { echo "check-deb: $*" >&2; exit 1; }
[ "$(command -v glance)" = /usr/bin/glance ] || fail "glance is not /usr/bin/glance"
[ "$(glance --version | head -1)" = "glance $(dpkg-deb -f "$deb" Version)" ] || fail "glance --version does not name the package's version"
glance render sphere --size 32x32 --spp 1 -o "$work/sphere.png" -q
[ -s "$work/sphere.png" ] || fail "no image"
man -w glance >/dev/null || fail "no man page"
[ -f /usr/share/bash-completion/completions/glance ] || fail "no bash completion"
[ -f /usr/share/glance/shaders/shading.glsl ] || fail "no shaders"
for f in /usr/bin/glance /usr/lib/x86_64-linux-gnu/libglance.so.* /usr/lib/x86_64-linux-gnu/libglance_gl.so.*; do
  [ -L "$f" ] && continue
  if readelf -d "$f" | grep -qE 'RUNPATH|RPATH'; then fail "$f has a RUNPATH"; fi
done
if command -v /usr/bin/python3 >/dev/null && /usr/bin/python3 -c "import numpy" 2>/dev/null; then
  /usr/bin/python3 -c "import glance; assert abs(glance.fresnel.dielectric(1.0, 1.5) - 0.04) < 1e-12" || fail "import glance failed"
fi
cmake -S "$src/tests/install/consumer" -B "$work/consumer" >/dev/null
cmake --build "$work/consumer" >/dev/null
"$work/consumer/consumer"
c++ "$src/tests/install/consumer/main.cpp" $(pkg-config --cflags --libs glance) -o "$work/consumer-pc"
"$work/consumer-pc"
apt-get remove -y -qq glance >/dev/null
[ ! -e /usr/bin/glance ] && [ ! -e /usr/include/glance/render/render.h ] || fail "files left after apt-get remove"
echo "check-deb: $(basename "$deb") installed, worked and was removed"
