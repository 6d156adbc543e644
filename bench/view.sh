#!/usr/bin/env bash
# The live path's benchmark (bench/README.md): frames per second of `glance view` for the
# teapot, the bunny and the dragon under city.hdr at 800x800 and 1920x1080, in a window under a
# private Xvfb (Mesa's llvmpipe where there is no GPU), every frame a new view (--spin 0.5, one
# sample per pixel: each frame renders a full pass, as while the user orbits); and the standard
# scene's whole-process time with --backend gl beside --backend cpu, interleaved in one run.
#
#   bench/view.sh [--frames N] [--runs N] [--build DIR] [--data DIR]
#
# Prints Markdown tables on stdout. Needs ../shared/data and Xvfb; times with bash's
# EPOCHREALTIME. Frame times exclude the first frame (start-up, shader compilation).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
frames=60 runs=5 build="$here/build" data="$here/../shared/data"
while [ $# -gt 0 ]; do
  case $1 in
    --frames) frames=$2; shift 2 ;;
    --runs) runs=$2; shift 2 ;;
    --build) build=$2; shift 2 ;;
    --data) data=$2; shift 2 ;;
    *) echo "usage: bench/view.sh [--frames N] [--runs N] [--build DIR] [--data DIR]" >&2; exit 2 ;;
  esac
done
glance="$build/glance"
[ -x "$glance" ] || { echo "bench/view.sh: build glance first ($glance not found)" >&2; exit 1; }
[ -f "$data/mesh/bunny.obj" ] || { echo "bench/view.sh: no $data/mesh/bunny.obj" >&2; exit 1; }
command -v Xvfb >/dev/null || { echo "bench/view.sh: needs Xvfb (apt-get install xvfb)" >&2; exit 1; }
work=$(mktemp -d)
exec 3>"$work/display"
Xvfb -displayfd 3 -screen 0 2000x1200x24 -nolisten tcp >/dev/null 2>&1 &
xvfb=$!
trap 'kill $xvfb 2>/dev/null; rm -rf "$work"' EXIT
for _ in $(seq 50); do [ -s "$work/display" ] && break; sleep 0.1; done
export DISPLAY=":$(head -1 "$work/display")"

view_json() { # view_json MODEL SIZE: the --timings line of one run
  "$glance" view "$1" --env "$data/env/city.hdr" --size "$2" --spp 1 --spin 0.5 --frames "$frames" \
    --screenshot "$work/shot.png" --timings -q 2>&1 | grep '^view:' | sed 's/^view: //'
}
field() { sed -n "s/.*\"$1\": \([0-9.]*\).*/\1/p"; }
renderer_of() { sed -n 's/.*"renderer": "\([^"]*\)".*/\1/p'; }

renderer=$(view_json teapot 64x64 | renderer_of)
echo "## glance view, $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
echo
echo "$renderer under Xvfb; $frames frames a run (the first left out), --spp 1 --spin 0.5."
echo
echo "| model | triangles | size | mean frame ms | median frame ms | fps (1000 / mean) |"
echo "|---|---|---|---|---|---|"
for model in "$data/mesh/teapot.obj" "$data/mesh/bunny.obj" "$data/mesh/dragon.obj"; do
  tris=$("$glance" info "$model" --json | sed -n 's/.*"triangles": \([0-9]*\).*/\1/p')
  for size in 800x800 1920x1080; do
    line=$(view_json "$model" "$size")
    printf "| %s | %s | %s | %.1f | %.1f | %.1f |\n" "$(basename "$model" .obj)" "$tris" "$size" \
      "$(field mean_ms <<<"$line")" "$(field median_ms <<<"$line")" "$(field fps <<<"$line")"
  done
done

# The standard scene (bench/render.sh), whole process, the two backends interleaved.
std=("$data/mesh/bunny.obj" --env "$data/env/city.hdr" --camera-pos 0,0,5 --look-at 0,0,0 --up 0,1,0
     --fov 30 --size 1024x1024 --spp 1 --blend schlick --ior 1.5 --shadows --quiet)
: >"$work/cpu"; : >"$work/gl"
"$glance" render "${std[@]}" -o "$work/std.png"; "$glance" render "${std[@]}" --backend gl -o "$work/std.png" # warm-up
for _ in $(seq "$runs"); do
  for backend in cpu gl; do
    t0=$EPOCHREALTIME
    "$glance" render "${std[@]}" --backend "$backend" -o "$work/std.png"
    t1=$EPOCHREALTIME
    echo "$t1 - $t0" | bc -l >>"$work/$backend"
  done
done
median() { sort -g "$1" | awk '{v[NR]=$1} END {m=(NR%2)?v[(NR+1)/2]:(v[NR/2]+v[NR/2+1])/2; printf "%.3f", m}'; }
echo
echo "### The standard scene, whole process (medians of $runs interleaved runs)"
echo
echo "| backend | seconds | / cpu |"
echo "|---|---|---|"
cpu=$(median "$work/cpu") gl=$(median "$work/gl")
printf "| cpu (Embree) | %s | 1.00 |\n| gl (%s; EGL, headless) | %s | %.2f |\n" "$cpu" "$renderer" "$gl" "$(echo "$gl / $cpu" | bc -l)"
