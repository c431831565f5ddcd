#!/usr/bin/env bash
# A public textured model with an emission texture, and a cut-out, against Blender's Cycles:
#   bench/peer/textured.sh HELMET.glb [BUILD] [OUT]     (about 15 minutes on 2 cores)
# HELMET.glb: Khronos' DamagedHelmet (glTF-Sample-Models, CC BY 4.0), e.g. from
# `fetch github:Techpro709/helm` (its DamagedHelmet.glb, 3.4 MB, 15452 triangles, five
# 2048^2 JPEG textures). bench/peer/textured/make_room.py puts it on the floor of a lit
# room under a cut-out lattice (alphaMode MASK). Cycles renders it at 4096 spp as the
# reference (bench/peer/cycles_render.py: qmcrad's model, flat shading, box filter, no
# denoising), and at 64 and 256 spp; qmcrad solves it at 10^6 and 4 10^6 paths and renders
# --flat at 4, 16 and 64 spp. Printed: each image's relative RMSE against the reference
# and its seconds (qmcrad: the solve plus the render).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
helmet="${1:?usage: textured.sh HELMET.glb [BUILD] [OUT]}"
build="${2:-$root/build}"
out="${3:-$root/out/textured}"
blender="$(command -v blender)" || { echo "textured.sh: needs blender (apt-get install blender)" >&2; exit 2; }
apps="$build/apps"
read -r eye look fov w h < <(python3 "$root/bench/peer/textured/make_room.py" "$out" "$helmet")
S="$out/scene.toml"
cmp() { "$apps/qmcrad-compare/qmcrad-compare" "$1" "$2" --metric relative_rmse; }
secs() { python3 -c "import json,sys; print(f\"{json.load(open(sys.argv[1]))['seconds']:.1f}\")" "$1"; }
cycles() {  # spp seed
  (cd "$out" && "$blender" -b --factory-startup -noaudio --python "$root/bench/peer/cycles_render.py" -- --obj room.obj \
    --gltf DamagedHelmet.glb --gltf lattice.gltf --eye "$eye" --look-at "$look" --up 0,1,0 --fov-y "$fov" --width "$w" \
    --height "$h" --spp "$1" --threads 2 --seed "$2" --flat --out "cycles-$1-$2.exr" --timing "cycles-$1-$2.json" \
    > "cycles-$1-$2.log" 2>&1)
}
cycles 4096 7
R="$out/cycles-4096-7.exr"
echo "| image | seconds | relative RMSE against Cycles 4096 spp |"
echo "|---|---:|---:|"
echo "| Cycles 4096 spp (the reference) | $(secs "$out/cycles-4096-7.json") | 0 |"
for spp in 64 256 1024; do
  cycles "$spp" 1
  echo "| Cycles $spp spp | $(secs "$out/cycles-$spp-1.json") | $(cmp "$out/cycles-$spp-1.exr" "$R") |"
done
for paths in 1000000 4000000; do
  start=$(date +%s.%N)
  "$apps/qmcrad-preprocess/qmcrad-preprocess" "$S" -o "$out/s-$paths.qrs" --paths "$paths" --threads 2 > /dev/null 2>&1
  solve=$(python3 -c "import sys; print(float(sys.argv[2]) - float(sys.argv[1]))" "$start" "$(date +%s.%N)")
  for spp in 4 16 64; do
    img="$out/qmcrad-$paths-$spp.exr"
    start=$(date +%s.%N)
    "$apps/qmcrad-render/qmcrad-render" "$S" "$out/s-$paths.qrs" -o "$img" --spp "$spp" --flat --threads 2 > /dev/null 2>&1
    t=$(python3 -c "import sys; print(f'{float(sys.argv[3]) - float(sys.argv[2]) + float(sys.argv[1]):.1f}')" "$solve" "$start" "$(date +%s.%N)")
    echo "| qmcrad $paths paths, --spp $spp | $t | $(cmp "$img" "$R") |"
  done
done
