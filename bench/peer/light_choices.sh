#!/usr/bin/env bash
# The direct-light choices side by side on one scene, at medium quality otherwise:
#   bench/peer/light_choices.sh SCENE REFERENCE [EXTRA PREPROCESS OPTIONS...]
# One solution (qmcrad-preprocess --quality medium), then qmcrad-render --quality medium
# with each --light-choice; prints the relative RMSE against REFERENCE (pixels above 1
# left out, as bench/peer/peer_bench.py scores), the render's seconds and rays, and
# error^2 x seconds (lower is better: the cost of a given error). REFERENCE "exact" is the
# furnace's image of ones. Needs the build (build/apps) and oiiotool.
set -euo pipefail
scene=$1 reference=$2
shift 2
here=$(cd "$(dirname "$0")/../.." && pwd)
apps=${QMCRAD_APPS:-$here/build/apps}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
exclude=(--exclude-above 1)
if [ "$reference" = exact ]; then
  read -r w h < <(python3 -c "import tomllib,sys; c=tomllib.load(open(sys.argv[1],'rb'))['cameras'][0]; print(c['width'], c['height'])" "$scene")
  oiiotool --pattern constant:color=1,1,1 "${w}x${h}" 3 -d float -o "$work/exact.exr"
  reference=$work/exact.exr exclude=()
fi
"$apps/qmcrad-preprocess/qmcrad-preprocess" "$scene" -o "$work/s.qsol" --quality medium "$@" > /dev/null
echo "| light choice | relative RMSE | seconds | rays | error² × seconds |"
echo "|---|---:|---:|---:|---:|"
for choice in all local stratified permutation; do
  "$apps/qmcrad-render/qmcrad-render" "$scene" "$work/s.qsol" -o "$work/r.exr" --quality medium --light-choice "$choice" \
    --json > "$work/r.json"
  e=$("$apps/qmcrad-compare/qmcrad-compare" "$work/r.exr" "$reference" --metric relative_rmse "${exclude[@]}" || true)
  python3 - "$choice" "$e" "$work/r.json" <<'PY'
import json, sys
choice, e, path = sys.argv[1], float(sys.argv[2]), sys.argv[3]
d = json.load(open(path))
rays = d["eye_rays"] + d["shadow_rays"] + d["gather_rays"]
print(f"| {choice} | {e:.4f} | {d['seconds']:.2f} | {rays:.3g} | {e * e * d['seconds']:.3g} |")
PY
done
