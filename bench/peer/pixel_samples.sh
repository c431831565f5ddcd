#!/usr/bin/env bash
# The pixel samplers against a converged Cycles image of the Cornell box, in one run:
#   bench/peer/pixel_samples.sh [BUILD] [OUT]      (about 9 minutes on 2 cores; needs blender)
# Cycles renders data/scenes/cornell-box at 4096 spp (bench/peer/cycles_render.py: qmcrad's
# model, box filter, 30 bounces, no denoising); qmcrad renders one solution of 4·10^6 paths
# at --spp 16 with --pixel-samples halton and owen-sobol, three seeds each. Printed: each
# image's relative RMSE against Cycles over all pixels and with the light's pixels left out
# (--exclude-above 1), and Cycles' own against qmcrad's converged reference
# (docs/results/peer/references/cornell-box).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${1:-$root/build}"
out="${2:-$root/out/pixel-samples}"
blender="$(command -v blender)" || { echo "pixel_samples.sh: needs blender (apt-get install blender)" >&2; exit 2; }
mkdir -p "$out"
S="$root/data/scenes/cornell-box/scene.toml"
apps="$build/apps"
cmp() { "$apps/qmcrad-compare/qmcrad-compare" "$@" --metric relative_rmse; }
"$apps/qmcrad-mesh/qmcrad-mesh" clean "$S" "$out/scene.obj" > /dev/null || [ $? -eq 1 ]
"$blender" -b --factory-startup -noaudio --python "$root/bench/peer/cycles_render.py" -- --obj "$out/scene.obj" \
  --eye 0.278,0.273,-0.8 --look-at 0.278,0.273,0 --up 0,1,0 --fov-y 39.3076 --width 256 --height 256 --spp 4096 \
  --threads 2 --seed 7 --out "$out/cycles-4096.exr" --timing "$out/cycles-4096.json" > "$out/cycles.log" 2>&1
C="$out/cycles-4096.exr"
R="$root/docs/results/peer/references/cornell-box/reference.exr"
echo "| image | against | all pixels | light left out |"
echo "|---|---|---:|---:|"
echo "| Cycles 4096 spp | qmcrad's converged reference | $(cmp "$C" "$R") | $(cmp "$C" "$R" --exclude-above 1) |"
"$apps/qmcrad-preprocess/qmcrad-preprocess" "$S" -o "$out/cornell.sol" --paths 4000000 --threads 2 > /dev/null 2>&1
for ps in halton owen-sobol; do
  for seed in 0 1 2; do
    img="$out/qmcrad-$ps-$seed.exr"
    "$apps/qmcrad-render/qmcrad-render" "$S" "$out/cornell.sol" -o "$img" --width 256 --height 256 --spp 16 \
      --pixel-samples "$ps" --seed "$seed" --threads 2 > /dev/null
    echo "| qmcrad --spp 16 --pixel-samples $ps --seed $seed | Cycles 4096 spp | $(cmp "$img" "$C") | $(cmp "$img" "$C" --exclude-above 1) |"
  done
done
