#!/usr/bin/env bash
# How glance's cost grows: time and peak memory against triangle count, pixels and threads, on
# the standard scene's settings (city.hdr, Schlick 1.5, shadows, 1 spp). Prints Markdown tables
# and writes an SVG plot.
#   bench/scaling.sh [--runs N] [--build DIR] [--data DIR] [--svg FILE]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
runs=3 build="$here/build" data="$here/../shared/data" svg="$here/bench/scaling.svg"
while [ $# -gt 0 ]; do
  case $1 in
    --runs) runs=$2; shift 2 ;;
    --build) build=$2; shift 2 ;;
    --data) data=$2; shift 2 ;;
    --svg) svg=$2; shift 2 ;;
    *) echo "usage: bench/scaling.sh [--runs N] [--build DIR] [--data DIR] [--svg FILE]" >&2; exit 2 ;;
  esac
done
glance="$build/glance"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# run NAME ARGS...: median wall seconds and largest peak MiB over $runs runs -> "$work/NAME"
run() {
  local name=$1; shift
  "$glance" "$@" --quiet -o "$work/out.png" 2>/dev/null
  : >"$work/$name.w"; : >"$work/$name.m"
  for _ in $(seq "$runs"); do
    local t0=$EPOCHREALTIME
    /usr/bin/time -f "%M" -o "$work/mem" "$glance" "$@" --quiet -o "$work/out.png"
    echo "$EPOCHREALTIME - $t0" | bc -l >>"$work/$name.w"
    cat "$work/mem" >>"$work/$name.m"
  done
  echo "$(sort -g "$work/$name.w" | awk '{v[NR]=$1} END {printf "%.3f", (NR%2)?v[(NR+1)/2]:(v[NR/2]+v[NR/2+1])/2}') $(sort -n "$work/$name.m" | tail -1 | awk '{printf "%.0f", $1/1024}')" >"$work/$name"
}
common=(--env "$data/env/city.hdr" --fov 30 --spp 1 --blend schlick --ior 1.5 --shadows)

"$build/bench/bench_subdivide" "$data/mesh/dragon.obj" "$work/dragon4.obj" 1 2>/dev/null
echo "## Triangles (1024x1024, default framing; medians of $runs runs, $(nproc) cores)"
echo
echo "| mesh | triangles | whole process s | peak MiB |"
echo "|---|---|---|---|"
for m in teapot:"$data/mesh/teapot.obj" bunny:"$data/mesh/bunny.obj" dragon:"$data/mesh/dragon.obj" dragon-subdivided:"$work/dragon4.obj"; do
  name=${m%%:*} file=${m#*:}
  tris=$("$glance" info "$file" --json | sed -n 's/.*"triangles": \([0-9]*\).*/\1/p')
  run "tri-$name" render "$file" "${common[@]}" --size 1024x1024
  read -r t mem <"$work/tri-$name"
  echo "| $name | $tris | $t | $mem |"
  echo "$tris $t $mem" >>"$work/tri.dat"
done
echo
echo "## Pixels (bunny, camera at (0, 0, 5))"
echo
echo "| size | Mpx | whole process s | peak MiB |"
echo "|---|---|---|---|"
for s in 512 724 1024 1448 2048 2896; do
  run "px-$s" render "$data/mesh/bunny.obj" "${common[@]}" --camera-pos 0,0,5 --look-at 0,0,0 --size "${s}x${s}"
  read -r t mem <"$work/px-$s"
  mpx=$(echo "$s * $s / 1000000" | bc -l)
  printf "| %sx%s | %.2f | %s | %s |\n" "$s" "$s" "$mpx" "$t" "$mem"
  echo "$mpx $t $mem" >>"$work/px.dat"
done
echo
echo "## Threads (standard scene, 1024x1024)"
echo
echo "| threads | whole process s | speed-up |"
echo "|---|---|---|"
for n in 1 2; do
  run "th-$n" render "$data/mesh/bunny.obj" "${common[@]}" --camera-pos 0,0,5 --look-at 0,0,0 --size 1024x1024 --threads "$n"
  read -r t mem <"$work/th-$n"
  [ "$n" = 1 ] && t1=$t
  printf "| %s | %s | %.2f |\n" "$n" "$t" "$(echo "$t1 / $t" | bc -l)"
  echo "$n $t" >>"$work/th.dat"
done

# The plot: whole-process time against triangles (log-log) and against megapixels.
awk -v out="$svg" '
  function px(x, lo, hi, x0, x1) { return x0 + (x - lo) / (hi - lo) * (x1 - x0) }
  FNR == 1 { f++ }
  f == 1 { tn++; tx[tn] = log($1) / log(10); ty[tn] = $2 }
  f == 2 { pn++; qx[pn] = $1; qy[pn] = $2 }
  END {
    print "<?xml version=\"1.0\" encoding=\"UTF-8\"?>" > out
    print "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"820\" height=\"340\" font-family=\"DejaVu Sans, sans-serif\" font-size=\"12\">" > out
    print "<rect width=\"820\" height=\"340\" fill=\"white\"/>" > out
    ymax = 0; for (i = 1; i <= tn; i++) if (ty[i] > ymax) ymax = ty[i]; for (i = 1; i <= pn; i++) if (qy[i] > ymax) ymax = qy[i]
    ymax = ymax * 1.1
    for (p = 0; p < 2; p++) {
      x0 = 60 + p * 400; x1 = x0 + 320; y0 = 40; y1 = 290
      printf "<rect x=\"%d\" y=\"%d\" width=\"320\" height=\"250\" fill=\"none\" stroke=\"#333\"/>\n", x0, y0 > out
      for (k = 0; k <= 4; k++) { v = ymax * k / 4; y = y1 - (y1 - y0) * k / 4
        printf "<line x1=\"%d\" y1=\"%.1f\" x2=\"%d\" y2=\"%.1f\" stroke=\"#ddd\"/><text x=\"%d\" y=\"%.1f\" text-anchor=\"end\">%.2f</text>\n", x0, y, x1, y, x0 - 6, y + 4, v > out }
      printf "<text x=\"%d\" y=\"25\">%s</text>\n", x0, p == 0 ? "whole-process seconds against triangles (log)" : "whole-process seconds against megapixels" > out
      pts = ""
      if (p == 0) { lo = 2.5; hi = 7; for (i = 1; i <= tn; i++) pts = pts sprintf("%.1f,%.1f ", px(tx[i], lo, hi, x0, x1), y1 - ty[i] / ymax * (y1 - y0))
        for (e = 3; e <= 7; e++) printf "<text x=\"%.1f\" y=\"308\" text-anchor=\"middle\">1e%d</text>\n", px(e, lo, hi, x0, x1), e > out }
      else { lo = 0; hi = 9; for (i = 1; i <= pn; i++) pts = pts sprintf("%.1f,%.1f ", px(qx[i], lo, hi, x0, x1), y1 - qy[i] / ymax * (y1 - y0))
        for (e = 0; e <= 8; e += 2) printf "<text x=\"%.1f\" y=\"308\" text-anchor=\"middle\">%d</text>\n", px(e, lo, hi, x0, x1), e > out }
      printf "<polyline points=\"%s\" fill=\"none\" stroke=\"#1f77b4\" stroke-width=\"2\"/>\n", pts > out
    }
    print "</svg>" > out }' "$work/tri.dat" "$work/px.dat"
echo
echo "Plot: $(basename "$svg")"
