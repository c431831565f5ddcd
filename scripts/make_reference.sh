#!/usr/bin/env bash
# A converged reference image of a scene, for the refinement's measurements (docs/RESULTS.md):
#   scripts/make_reference.sh SCENE OUT_DIR [PATHS_PER_HALF] [SPP] [LEVEL] [MAX_SPP] [PIXEL_ERROR]
# Two independent halves, each a particle pass of PATHS_PER_HALF Owen-scrambled Sobol
# paths (seeds 1 and 2) on every triangle split uniformly LEVEL times, rendered at OS SPP,
# SR 16 with its own seed (and, with MAX_SPP, adaptive oversampling up to MAX_SPP eye rays
# at --pixel-error PIXEL_ERROR, default 0.005: the lights' edges converge too); the
# reference is their mean, and
# the halves' relative RMSE over 2 is the reference's own error (printed and written to
# OUT_DIR/reference.json).
# A half's solution already in OUT_DIR (halfN.qsol) is kept when REUSE=1.
# Needs the build (build/apps) and oiiotool (openimageio-tools).
set -euo pipefail
scene=$1 out=$2 paths=${3:-50000000} spp=${4:-1024} level=${5:-5} max_spp=${6:-0} pixel_error=${7:-0.005}
adaptive=()
if [ "$max_spp" -gt "$spp" ]; then adaptive=(--max-spp "$max_spp" --pixel-error "$pixel_error"); fi
here=$(cd "$(dirname "$0")/.." && pwd)
apps=${QMCRAD_APPS:-$here/build/apps}
mkdir -p "$out"
for half in 1 2; do
  [ "${REUSE:-0}" = 1 ] && [ -f "$out/half$half.qsol" ] ||
  "$apps/qmcrad-preprocess/qmcrad-preprocess" "$scene" -o "$out/half$half.qsol" --refine "uniform:$level" \
    --sequence sobol-owen --seed "$half" --paths "$paths" > /dev/null
  "$apps/qmcrad-render/qmcrad-render" "$scene" "$out/half$half.qsol" -o "$out/half$half.exr" --spp "$spp" --gather 16 \
    --seed "$half" "${adaptive[@]}" > /dev/null
done
oiiotool "$out/half1.exr" "$out/half2.exr" --add --mulc 0.5 -d float -o "$out/reference.exr"
own=$("$apps/qmcrad-compare/qmcrad-compare" "$out/half1.exr" "$out/half2.exr" --metric relative_rmse --exclude-above 1 || true)
echo "{\"scene\": \"$scene\", \"paths_per_half\": $paths, \"spp\": $spp, \"max_spp\": $max_spp, \"pixel_error\": $pixel_error, \"level\": $level, \"halves_relative_rmse\": $own}" \
  > "$out/reference.json"
echo "reference $out/reference.exr; its own relative RMSE (the halves' over 2): $(python3 -c "print($own / 2)")"
