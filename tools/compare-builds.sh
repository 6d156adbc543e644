#!/usr/bin/env bash
# Renders a fixed set of images and tables with one glance binary into a folder, so that two
# builds (before and after a change that must not alter results) can be compared byte for byte:
#
#   tools/compare-builds.sh GLANCE_EXE OUT_DIR [DATA_DIR]     # renders into OUT_DIR
#   cmp -s / diff -r OUT_A OUT_B                               # then compare two folders
#
# The set: the README gallery (glance.png, the two spheres, compare, the plots), glance compare
# with every extra panel and with a metal, bench/render.sh's standard scene and its variants
# (as .pfm, the exact float radiance, and as .png), every blend on a dielectric, an F0 and a
# metal, rotation, shadows and backgrounds, glance fresnel tables for every model, the polarizer,
# every AOV layer, a glTF with materials, and the OpenGL backend on the same kinds of scene.
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
exe=$1 out=$2 data=${3:-$(cd "$(dirname "$0")/.." && pwd)/../shared/data}
mkdir -p "$out"
# Outputs are named relative to OUT_DIR: PNG and EXR files record their command line.
case $exe in */*) exe=$(cd "$(dirname "$exe")" && pwd)/$(basename "$exe") ;; esac
data=$(cd "$data" 2>/dev/null && pwd || echo "$data")
cd "$out" && out=.
g() { "$exe" "$@" --quiet; }
# README gallery
g render -o "$out/glance.png"
g render -o "$out/glance.pfm"
g render sphere --blend schlick --ior 1.5 --env-range ldr -o "$out/sphere_ldr.png"
g render sphere --blend schlick --ior 1.5 --env-range hdr -o "$out/sphere_hdr.png"
g compare -o "$out/compare.png"
"$exe" plot --ior 1.33,1.5,2.42,0.6667 -o "$out/fresnel.svg"
"$exe" plot --ior 1.33,1.5,2.42,0.6667 -o "$out/fresnel.png"
"$exe" plot --ior '' --material gold,copper,aluminium -o "$out/metals.svg"
g compare --panels exact,cook-torrance,fresnel-aov,diff --size 160x160 -o "$out/compare_panels.png"
g compare --material gold --panels exact,fresnel-aov,diff --size 160x160 -o "$out/compare_gold.png"
# bench/render.sh's scenes (the same arguments), when the shared data is there
if [ -f "$data/mesh/bunny.obj" ]; then
  std=(render "$data/mesh/bunny.obj" --env "$data/env/city.hdr" --camera-pos 0,0,5 --look-at 0,0,0 --up 0,1,0
       --fov 30 --blend schlick --ior 1.5 --shadows)
  g "${std[@]}" --size 1024x1024 --spp 1 -o "$out/bench_standard.pfm"
  g "${std[@]}" --size 1024x1024 --spp 1 -o "$out/bench_standard.png"
  g "${std[@]}" --size 1920x1080 --spp 4 -o "$out/bench_hd-4spp.pfm"
  g render "$data/mesh/dragon.obj" --env "$data/env/city.hdr" --fov 30 --size 1024x1024 --spp 1 --blend schlick \
    --ior 1.5 --shadows -o "$out/bench_dragon.pfm"
fi
# every blend on a dielectric, an F0, a dielectric below 1 and a metal
for blend in constant:0.25 exact cook-torrance schlick schlick:0.7 schlick:1; do
  g render sphere --size 96x96 --blend "$blend" -o "$out/sphere_$blend.pfm"
  g render teapot --size 96x96 --blend "$blend" --f0 0.04 --shadows -o "$out/teapot_f0_$blend.pfm"
  [ "$blend" = schlick:0.7 ] || g render sphere --size 96x96 --blend "$blend" --ior 0.6667 -o "$out/sphere_below1_$blend.pfm"
  [ "$blend" = cook-torrance ] || g render torus --size 96x96 --blend "$blend" --material gold -o "$out/torus_gold_$blend.pfm"
done
g render teapot --size 128x96 --spp 3 --env-rotate 37 --shadows --background transparent -o "$out/teapot_rot_transparent.exr"
g render torus --size 96x128 --spp 16 --background 0.2,0.3,0.4 --material water --fov 55 -o "$out/torus_colour_bg.pfm"
g render teapot --size 96x96 --env-range ldr --diffuse 0.1,0.2,0.3 --specular 0.9,0.8,0.7 --shininess 12 -o "$out/teapot_look.pfm"
# glance fresnel tables
for m in exact cook-torrance schlick conductor; do
  "$exe" fresnel --model "$m" --steps 90 --format csv >"$out/fresnel_$m.csv"
done
"$exe" fresnel --model exact --ior 0.6667 --steps 90 --format json >"$out/fresnel_below1.json"
"$exe" fresnel --model schlick --f0 0.04 --f90 0.8 --steps 30 >"$out/fresnel_f90.txt"
"$exe" fresnel --material gold --steps 18 --format json >"$out/fresnel_gold.json"
"$exe" fresnel --model conductor --ior 0.2 --k 3 --angles 0,45,80 --format csv >"$out/fresnel_conductor.csv"
"$exe" fresnel --schlick-error --material all --format csv >"$out/schlick_error.csv"
# the polarizer (CPU), the AOV layers, a glTF with its materials and camera
g render sphere --size 96x96 --blend exact --polarizer 0 -o "$out/sphere_polarizer_0.pfm"
g render teapot --size 96x96 --blend exact --polarizer 90 --material gold -o "$out/teapot_polarizer_90_gold.pfm"
g render teapot --size 96x80 --blend exact --aov fresnel,fresnel_s,fresnel_p,mirror,blinn_phong,normal,position,depth,light_visibility,uv,material_id,alpha \
  --shadows -o "$out/teapot_aov.exr"
models=$repo/examples/models
g render "$models/blender-style.gltf" --size 120x90 -o "$out/gltf_materials.pfm"
g render "$models/blender-style.gltf" --size 120x90 --camera auto --blend exact --aov material_id,uv -o "$out/gltf_aov.exr"
# the OpenGL backend (headless EGL on llvmpipe here): the same scenes where it takes them
if "$exe" render sphere --size 8x8 --backend gl --quiet -o "$out/.gl-probe.pfm" 2>/dev/null; then
  rm -f "$out/.gl-probe.pfm"
  g render --backend gl -o "$out/gl_glance.pfm"
  g render --backend gl --spp 1 -o "$out/gl_glance_1spp.png"
  for blend in constant:0.25 exact cook-torrance schlick schlick:0.7; do
    g render sphere --backend gl --size 96x96 --blend "$blend" -o "$out/gl_sphere_$blend.pfm"
  done
  g render torus --backend gl --size 96x96 --blend conductor --material gold -o "$out/gl_torus_gold.pfm"
  g render torus --backend gl --size 96x96 --blend f82-tint --material gold -o "$out/gl_torus_gold_f82.pfm"
  g render sphere --backend gl --size 96x96 --blend exact --polarizer 30 -o "$out/gl_sphere_polarizer_30.pfm"
  g render teapot --backend gl --size 96x96 --shadows --background transparent --tonemap reinhard -o "$out/gl_teapot_shadows.png"
  g render "$models/blender-style.gltf" --backend gl --size 120x90 -o "$out/gl_gltf_materials.pfm"
else
  echo "compare-builds: no OpenGL (--backend gl failed); GL renders skipped" >&2
fi
