#!/usr/bin/env bash
# The render benchmark (bench/README.md): glance on the standard scene and its variants, whole
# process and per stage, against the Embree floor (the same primary and shadow rays traced with
# no shading and no output), and the peers on the standard scene when --peers is given.
#
#   bench/render.sh [--runs N] [--peers] [--build DIR] [--baseline DIR] [--data DIR]
#
# --baseline DIR: a build of an earlier glance (e.g. `git worktree add /tmp/base REV` built in
# /tmp/base/build), timed in the same run on the same scenes for the "nothing slower" goals.
# Ends with the goals of bench/README.md ("Goals"), each with its figure from this run.
#
# Prints Markdown tables on stdout. Needs ../shared/data (meshes and maps). Medians of N runs
# (default 5); spreads as min-max. Timing uses bash's EPOCHREALTIME and GNU time for peak memory.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
runs=5 peers=0 build="$here/build" data="$here/../shared/data" baseline=""
while [ $# -gt 0 ]; do
  case $1 in
    --runs) runs=$2; shift 2 ;;
    --peers) peers=1; shift ;;
    --build) build=$2; shift 2 ;;
    --baseline) baseline=$2; shift 2 ;;
    --data) data=$2; shift 2 ;;
    *) echo "usage: bench/render.sh [--runs N] [--peers] [--build DIR] [--baseline DIR] [--data DIR]" >&2; exit 2 ;;
  esac
done
glance="$build/glance"
[ -x "$glance" ] || { echo "bench/render.sh: build glance first ($glance not found)" >&2; exit 1; }
[ -f "$data/mesh/bunny.obj" ] || { echo "bench/render.sh: no $data/mesh/bunny.obj" >&2; exit 1; }
command -v /usr/bin/time >/dev/null || { echo "bench/render.sh: needs GNU time (apt-get install time)" >&2; exit 1; }
work=$(mktemp -d)
# BENCH_KEEP=DIR keeps every program's image there, to look at.
trap '[ -n "${BENCH_KEEP:-}" ] && mkdir -p "$BENCH_KEEP" && cp "$work"/*.png "$BENCH_KEEP"/; rm -rf "$work"' EXIT

# median, min and max of numbers on stdin
stats() { sort -g | awk '{v[NR]=$1} END {m=(NR%2)?v[(NR+1)/2]:(v[NR/2]+v[NR/2+1])/2; printf "%.3f %.3f %.3f\n", m, v[1], v[NR]}'; }

# time_cmd NAME CMD...: runs CMD $runs times (after one warm-up); leaves wall seconds in
# $work/NAME.wall, peak KiB in $work/NAME.rss and stderr of the last run in $work/NAME.err.
time_cmd() {
  local name=$1; shift
  "$@" >/dev/null 2>"$work/$name.err" || { echo "bench/render.sh: $name failed:" >&2; tail -5 "$work/$name.err" >&2; exit 1; }
  : >"$work/$name.wall"; : >"$work/$name.rss"; : >"$work/$name.stages"
  for _ in $(seq "$runs"); do
    local t0=$EPOCHREALTIME
    /usr/bin/time -f "%M" -o "$work/$name.mem" "$@" >/dev/null 2>"$work/$name.err"
    local t1=$EPOCHREALTIME
    echo "$t1 - $t0" | bc -l >>"$work/$name.wall"
    cat "$work/$name.mem" >>"$work/$name.rss"
    grep '^timings:' "$work/$name.err" >>"$work/$name.stages" || true
  done
}
# time_pair K A B: one timed run each of the commands in the arrays cmd_A and cmd_B (their
# results under the names A and B), A first when K is odd and B first when it is even, so that a
# slow minute of the machine falls on both halves of a pair and on either first equally often.
time_pair() {
  local first=$2 second=$3 saved=$runs
  if [ $(($1 % 2)) = 0 ]; then first=$3 second=$2; fi
  local -n first_cmd="cmd_$first" second_cmd="cmd_$second"
  runs=1
  time_cmd "$first" "${first_cmd[@]}"
  time_cmd "$second" "${second_cmd[@]}"
  runs=$saved
}
stage() { # stage NAME KEY: median of a --timings key over the runs
  sed -n "s/.*\"$2\": \([0-9.]*\).*/\1/p" "$work/$1.stages" | stats | cut -d' ' -f1
}
median() { stats <"$work/$1.wall" | cut -d' ' -f1; }
spread() { stats <"$work/$1.wall" | awk '{print $2 "-" $3}'; }
peak_mib() { sort -n "$work/$1.rss" | tail -1 | awk '{printf "%.0f", $1/1024}'; }
# the median over the runs of each run's peak, MiB to one decimal: what two builds are compared by
# (the largest of five peaks moved by a huge page, 2 MiB, between runs of one build)
median_peak_mib() { stats <"$work/$1.rss" | awk '{printf "%.1f", $1/1024}'; }

std_args=(render "$data/mesh/bunny.obj" --env "$data/env/city.hdr" --camera-pos 0,0,5 --look-at 0,0,0 --up 0,1,0
          --fov 30 --size 1024x1024 --spp 1 --blend schlick --ior 1.5 --shadows --quiet)
declare -A scene_args=(
  [standard]="${std_args[*]}"
  [hd-4spp]="$(echo "${std_args[*]}" | sed 's/--size 1024x1024 --spp 1/--size 1920x1080 --spp 4/')"
  [dragon]="render $data/mesh/dragon.obj --env $data/env/city.hdr --fov 30 --size 1024x1024 --spp 1 --blend schlick --ior 1.5 --shadows --quiet"
  [teapot-default]="render --quiet"
)
echo "## glance, $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), medians of $runs runs"
echo
echo "| scene | whole process s (spread) | peak MiB | load mesh | load map | BVH | render | encode+write | floor (trace only) | render / floor | Mpx/s (render) | Mpx/s (whole) |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|"
for scene in standard hd-4spp dragon teapot-default; do
  read -r -a args <<<"${scene_args[$scene]}"
  time_cmd "$scene" "$glance" "${args[@]}" --timings -o "$work/$scene.png"
  time_cmd "$scene-floor" "$glance" "${args[@]}" --timings --trace-only
  mpx=$(sed -n 's/.*"megapixels": \([0-9.]*\).*/\1/p' "$work/$scene.stages" | head -1)
  render=$(stage "$scene" render) floor=$(stage "$scene-floor" trace)
  ew=$(echo "$(stage "$scene" encode) + $(stage "$scene" write)" | bc -l)
  printf "| %s | %s (%s) | %s | %s | %s | %s | %s | %.3f | %s | %.2f | %.1f | %.1f |\n" "$scene" "$(median "$scene")" "$(spread "$scene")" \
    "$(peak_mib "$scene")" "$(stage "$scene" load_model)" "$(stage "$scene" load_env)" "$(stage "$scene" bvh)" "$render" "$ew" \
    "$floor" "$(echo "$render / $floor" | bc -l)" "$(echo "$mpx / $render" | bc -l)" "$(echo "$mpx / $(median "$scene")" | bc -l)"
done
echo
echo "Stage times are seconds (medians). The floor traces the same primary and shadow rays as the render"
echo "(rtcIntersect1M / rtcOccluded1M per 16x16 tile, all threads) and does nothing else."

goals() { # the goals of bench/README.md, each with this run's figure
  echo
  echo "## Goals (this run)"
  echo
  # The irreducible parts of the standard scene: starting the process (glance --help loads every
  # library glance links and exits), the Embree floor (the trace stage of --trace-only), the BVH
  # build, and reading the input bytes (cat of the mesh and the map, from the page cache).
  time_cmd start "$glance" --help
  time_cmd read-inputs cat "$data/mesh/bunny.obj" "$data/env/city.hdr"
  local irreducible whole
  irreducible=$(echo "$(median start) + $(stage standard-floor trace) + $(stage standard bvh) + $(median read-inputs)" | bc -l)
  whole=$(median standard)
  echo "| goal | figure | met |"
  echo "|---|---|---|"
  met() { [ "$(echo "$1" | bc -l)" = 1 ] && echo yes || echo no; }
  printf "| standard scene within 2x of its irreducible parts (start %.3f + floor %.3f + BVH %.3f + reading %.3f = %.3f s) | %.2fx | %s |\n" \
    "$(median start)" "$(stage standard-floor trace)" "$(stage standard bvh)" "$(median read-inputs)" "$irreducible" \
    "$(echo "$whole / $irreducible" | bc -l)" "$(met "$whole / $irreducible <= 2")"
  # glance against a peer and against the baseline in alternated pairs (time_pair), the median of
  # the pairs' ratios: the tables' medians come from runs minutes apart, and this machine's speed
  # moves by 10-20% from one minute to the next. The tables' ratio is shown beside.
  cmd_g1=("$glance" "${std[@]}" -o "$work/pair-glance.png")
  paired_ratio() { # NAME PAIRS: median of the pairs' ratios NAME / g1
    : >"$work/ratio-$1"
    for k in $(seq "$2"); do
      time_pair "$k" g1 "$1"
      echo "$(cat "$work/$1.wall") / $(cat "$work/g1.wall")" | bc -l >>"$work/ratio-$1"
    done
    stats <"$work/ratio-$1" | cut -d' ' -f1
  }
  for peer in povray:15 f3d:30; do
    local name=${peer%%:*} want=${peer##*:}
    if [ -f "$work/$name.wall" ]; then
      if [ "$name" = povray ]; then cmd_p1=("${cmd_povray[@]}"); else cmd_p1=("${cmd_f3d[@]}"); fi
      local pr tr
      pr=$(paired_ratio p1 "$runs") tr=$(echo "$(median "$name") / $whole" | bc -l)
      printf "| standard scene >= %sx faster than %s (whole process; median of %s alternated pairs' ratios) | %.1fx (the tables' medians: %.1fx) | %s |\n" \
        "$want" "$name" "$runs" "$pr" "$tr" "$(met "$pr >= $want")"
    else
      printf "| standard scene >= %sx faster than %s (whole process) | not measured (--peers, %s not installed) | - |\n" "$want" "$name" "$name"
    fi
  done
  if [ -n "$baseline" ]; then
    read -r -a dargs <<<"${scene_args[dragon]}"
    cmd_g1=("$glance" "${dargs[@]}" -o "$work/pair-dragon.png")
    cmd_b1=("$baseline/glance" "${dargs[@]}" -o "$work/pair-base-dragon.png")
    local dr
    dr=$(paired_ratio b1 "$runs")
    printf "| dragon >= 3x faster than before (the baseline, this run; median of %s alternated pairs' ratios) | %.2fx (the tables' medians: %.2fx, %s s against %s s) | %s |\n" \
      "$runs" "$dr" "$(echo "$(median base-dragon) / $(median dragon)" | bc -l)" "$(median dragon)" "$(median base-dragon)" "$(met "$dr >= 3")"
  else
    printf "| dragon >= 3x faster than before (1.284 s, bench/README.md's figure of 2026-12-13) | %.2fx (%s s) | %s |\n" \
      "$(echo "1.284 / $(median dragon)" | bc -l)" "$(median dragon)" "$(met "1.284 / $(median dragon) >= 3")"
  fi
  for scene in standard dragon; do
    # In pairs (time_pair), the median of the pairs' ratios: the table's two medians come from
    # runs minutes apart.
    local r args
    read -r -a args <<<"${scene_args[$scene]}"
    cmd_r1=("$glance" "${args[@]}" --timings -o "$work/$scene.png")
    cmd_f1=("$glance" "${args[@]}" --timings --trace-only)
    : >"$work/ratio-$scene-floor"
    for k in $(seq "$runs"); do
      time_pair "$k" r1 f1
      echo "$(stage r1 render) / $(stage f1 trace)" | bc -l >>"$work/ratio-$scene-floor"
    done
    r=$(stats <"$work/ratio-$scene-floor" | cut -d' ' -f1)
    printf "| %s: render stage <= 1.5x the Embree floor (median of the pairs' ratios) | %.2fx | %s |\n" "$scene" "$r" "$(met "$r <= 1.5")"
  done
  for spp in 4 16; do
    local a=("${std[@]}")
    for i in "${!a[@]}"; do [ "${a[$i]}" = --spp ] && a[$((i + 1))]=$spp; done
    local e=("${a[@]}") # std is --blend schlick
    for i in "${!e[@]}"; do [ "${e[$i]}" = --blend ] && e[$((i + 1))]=exact; done
    # In pairs (time_pair), the median of the pairs' ratios (a ratio of medians moved 5-7% either
    # way between runs).
    cmd_s1=("$glance" "${a[@]}" --timings -o "$work/schlick-$spp.png")
    cmd_e1=("$glance" "${e[@]}" --timings -o "$work/exact-$spp.png")
    : >"$work/ratio-$spp.wall"; : >"$work/ratio-$spp.render"
    for k in $(seq "$runs"); do
      time_pair "$k" s1 e1
      echo "$(cat "$work/e1.wall") / $(cat "$work/s1.wall")" | bc -l >>"$work/ratio-$spp.wall"
      echo "$(stage e1 render) / $(stage s1 render)" | bc -l >>"$work/ratio-$spp.render"
    done
    local w r
    w=$(stats <"$work/ratio-$spp.wall" | cut -d' ' -f1)
    r=$(stats <"$work/ratio-$spp.render" | cut -d' ' -f1)
    printf "| exact within 5%% of Schlick, %s spp (median of the pairs' ratios): whole process / render stage | %.3fx / %.3fx | %s |\n" "$spp" "$w" "$r" \
      "$(met "$w <= 1.05 && $r <= 1.05")"
  done
  if [ -n "$baseline" ]; then
    for scene in standard dragon teapot-default compare hd-16spp; do
      local ratio
      ratio=$(echo "$(median "$scene") / $(median "base-$scene")" | bc -l)
      local mem base_mem
      mem=$(median_peak_mib "$scene") base_mem=$(median_peak_mib "base-$scene")
      printf "| %s not slower than the baseline, peak memory not higher (medians of the runs' peaks) | %.2fx the time (%s s against %s s), %s MiB against %s MiB | %s |\n" \
        "$scene" "$ratio" "$(median "$scene")" "$(median "base-$scene")" "$mem" "$base_mem" \
        "$(met "$ratio <= 1.0 && $mem <= $base_mem")"
    done
  else
    echo "| nothing slower, peak memory not higher | not measured (--baseline DIR) | - |"
  fi
}

# The scenes the baseline is timed on, and ours that the table above did not time.
read -r -a std <<<"${scene_args[standard]}"
hd16=("${std[@]}")
for i in "${!hd16[@]}"; do
  [ "${hd16[$i]}" = 1024x1024 ] && hd16[$i]=1920x1080
  [ "${hd16[$i]}" = --spp ] && hd16[$((i + 1))]=16
done
time_cmd compare "$glance" compare --quiet -o "$work/compare.png"
time_cmd hd-16spp "$glance" "${hd16[@]}" -o "$work/hd16.png"
if [ -n "$baseline" ]; then
  [ -x "$baseline/glance" ] || { echo "bench/render.sh: no $baseline/glance" >&2; exit 1; }
  for scene in standard dragon teapot-default; do
    read -r -a args <<<"${scene_args[$scene]}"
    time_cmd "base-$scene" "$baseline/glance" "${args[@]}" -o "$work/base-$scene.png"
  done
  time_cmd base-compare "$baseline/glance" compare --quiet -o "$work/base-compare.png"
  time_cmd base-hd-16spp "$baseline/glance" "${hd16[@]}" -o "$work/base-hd16.png"
fi

[ "$peers" = 1 ] || { goals; exit 0; }

# ---- peers on the standard scene -------------------------------------------------------------
light=$("$glance" info "$data/env/city.hdr" --json | tr -d '\n ' | sed -n 's/.*"light":{"direction":\[\([^]]*\)\].*/\1/p')
IFS=, read -r lx ly lz <<<"$light"

# POV-Ray: the mesh as mesh2 with smooth normals (z mirrored: POV-Ray is left-handed).
awk -v out="$work/bunny.inc" '
  $1=="v" {n++; x[n]=$2; y[n]=$3; z[n]=-$4}
  $1=="f" {m++; split($2,a,"/"); split($3,b,"/"); split($4,c,"/"); A[m]=a[1]; B[m]=b[1]; C[m]=c[1]
           ux=x[b[1]]-x[a[1]]; uy=y[b[1]]-y[a[1]]; uz=z[b[1]]-z[a[1]]; vx=x[c[1]]-x[a[1]]; vy=y[c[1]]-y[a[1]]; vz=z[c[1]]-z[a[1]]
           nx=uy*vz-uz*vy; ny=uz*vx-ux*vz; nz=ux*vy-uy*vx
           for (k in tmp) delete tmp[k]
           NX[a[1]]+=nx; NY[a[1]]+=ny; NZ[a[1]]+=nz; NX[b[1]]+=nx; NY[b[1]]+=ny; NZ[b[1]]+=nz; NX[c[1]]+=nx; NY[c[1]]+=ny; NZ[c[1]]+=nz}
  END {
    print "mesh2 {" > out
    printf "vertex_vectors { %d", n > out; for (i=1;i<=n;i++) printf ",<%s,%s,%s>", x[i], y[i], z[i] > out; print "}" > out
    printf "normal_vectors { %d", n > out
    for (i=1;i<=n;i++) { l=sqrt(NX[i]^2+NY[i]^2+NZ[i]^2); if (l==0) l=1; printf ",<%g,%g,%g>", NX[i]/l, NY[i]/l, NZ[i]/l > out }
    print "}" > out
    printf "face_indices { %d", m > out; for (i=1;i<=m;i++) printf ",<%d,%d,%d>", A[i]-1, B[i]-1, C[i]-1 > out; print "}" > out
    print "}" > out }' "$data/mesh/bunny.obj"
cat >"$work/standard.pov" <<POV
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { perspective location <0,0,-5> up y right x*image_width/image_height look_at <0,0,0> angle 30 }
sky_sphere { pigment { image_map { hdr "$data/env/city.hdr" map_type 1 interpolate 2 } } scale <-1,1,1> }
light_source { <$lx,$ly,$(echo "-1 * $lz" | bc -l)>*1000 color rgb <3.04,2.80,1.95>/pi parallel point_at <0,0,0> }
object { #include "$work/bunny.inc"
  texture { pigment { rgb <0.30,0.05,0.035> } finish { diffuse 1 specular 0.5 roughness 1/80 reflection { 0, 1 fresnel on } conserve_energy } }
  interior { ior 1.5 } }
POV
printf 'camera { location <0,0,-5> look_at <0,0,0> }\nsphere { <0,0,0>, 1 pigment { rgb 1 } }\n' >"$work/trivial.pov"
pov=(povray -D -A +FN +W1024 +H1024 "+WT$(nproc)" -GA)

f3d=(xvfb-run -a f3d --geometry-only --resolution=1024,1024 --camera-position=0,0,5 --camera-focal-point=0,0,0
     --camera-view-up=0,1,0 --camera-view-angle=30)
blender_py="$work/cycles.py"
cat >"$blender_py" <<PY
import bpy, sys, math
argv = sys.argv[sys.argv.index("--") + 1:]
mesh, hdr, out, size = argv[0], argv[1], argv[2], int(argv[3])
bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
scene.render.engine = 'CYCLES'
scene.cycles.samples = 1
scene.cycles.device = 'CPU'
scene.cycles.use_denoising = False
scene.render.resolution_x = scene.render.resolution_y = size
scene.render.resolution_percentage = 100
scene.render.image_settings.file_format = 'PNG'
scene.render.filepath = out
if mesh != "none":
    bpy.ops.import_scene.obj(filepath=mesh, axis_forward='-Z', axis_up='Y')
    for o in bpy.context.selected_objects:
        bpy.ops.object.shade_smooth()
        m = bpy.data.materials.new("glass"); m.use_nodes = True
        p = m.node_tree.nodes["Principled BSDF"]; p.inputs["Base Color"].default_value = (0.30, 0.05, 0.035, 1); p.inputs["IOR"].default_value = 1.5
        o.data.materials.clear(); o.data.materials.append(m); o.active_material = m
world = bpy.data.worlds.new("w"); world.use_nodes = True; scene.world = world
env = world.node_tree.nodes.new("ShaderNodeTexEnvironment"); env.image = bpy.data.images.load(hdr)
world.node_tree.links.new(env.outputs["Color"], world.node_tree.nodes["Background"].inputs["Color"])
cam = bpy.data.objects.new("cam", bpy.data.cameras.new("cam")); scene.collection.objects.link(cam); scene.camera = cam
cam.location = (0, -5, 0); cam.rotation_euler = (math.pi / 2, 0, 0); cam.data.angle = math.radians(30)
bpy.ops.render.render(write_still=True)
PY

echo
echo "## Peers on the standard scene (same machine, same run)"
echo
echo "| renderer | whole process s (spread) | trivial scene s | per frame s | glance whole-process ratio | glance per-frame ratio |"
echo "|---|---|---|---|---|---|"
time_cmd trivial-glance "$glance" render sphere --size 16x16 --spp 1 --quiet -o "$work/t.png"
g_whole=$(median standard); g_frame=$(echo "$g_whole - $(median trivial-glance)" | bc -l)
printf "| glance | %s (%s) | %s | %.3f | 1 | 1 |\n" "$g_whole" "$(spread standard)" "$(median trivial-glance)" "$g_frame"
peer_row() { # NAME
  local whole triv frame
  whole=$(median "$1"); triv=$(median "$1-trivial"); frame=$(echo "$whole - $triv" | bc -l)
  printf "| %s | %s (%s) | %s | %.3f | %.1fx faster | %.1fx faster |\n" "$1" "$whole" "$(spread "$1")" "$triv" "$frame" \
    "$(echo "$whole / $g_whole" | bc -l)" "$(echo "$frame / $g_frame" | bc -l)"
}
if command -v povray >/dev/null; then
  cmd_povray=(env -C "$work" "${pov[@]}" "+I$work/standard.pov" "+O$work/pov.png")
  time_cmd povray "${cmd_povray[@]}"
  time_cmd povray-trivial env -C "$work" "${pov[@]}" +W16 +H16 "+I$work/trivial.pov" "+O$work/pt.png"
  peer_row povray
fi
if command -v f3d >/dev/null && command -v xvfb-run >/dev/null; then
  cmd_f3d=("${f3d[@]}" --hdri="$data/env/city.hdr" --output="$work/f3d.png" "$data/mesh/bunny.obj")
  time_cmd f3d "${cmd_f3d[@]}"
  printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' >"$work/tri.obj"
  time_cmd f3d-trivial "${f3d[@]}" --resolution=16,16 --output="$work/f3dt.png" "$work/tri.obj"
  peer_row f3d
fi
if command -v blender >/dev/null; then
  time_cmd cycles blender -b --python "$blender_py" -- "$data/mesh/bunny.obj" "$data/env/city.hdr" "$work/cy.png" 1024
  time_cmd cycles-trivial blender -b --python "$blender_py" -- none "$data/env/city.hdr" "$work/cyt.png" 16
  peer_row cycles
fi
echo
echo "Per frame = whole process minus the same program's start-up on a trivial scene."
goals
