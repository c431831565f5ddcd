#!/usr/bin/env bash
# The refinement's trade, measured (docs/RESULTS.md, "Elements"): image error against a
# converged reference (scripts/make_reference.sh) versus elements versus seconds.
#   scripts/measure_refinement.sh SCENE REFERENCE.exr OUT_DIR [PATHS] [SPP] [SR] [MODES...]
# MODES default: none uniform:1 uniform:2 uniform:3 uniform:4 auto. Prints a Markdown table:
# relative RMSE over the pixels the light does not cover (qmcrad-compare --metric
# relative_rmse --exclude-above 1), elements, preprocess and render seconds.
set -euo pipefail
scene=$1 ref=$2 out=$3 paths=${4:-2000000} spp=${5:-64} sr=${6:-16}
shift $(( $# < 6 ? $# : 6 ))
modes=("$@")
[ ${#modes[@]} -gt 0 ] || modes=(none uniform:1 uniform:2 uniform:3 uniform:4 auto)
here=$(cd "$(dirname "$0")/.." && pwd)
apps=${QMCRAD_APPS:-$here/build/apps}
mkdir -p "$out"
field() { python3 -c "import json,sys; print(json.load(sys.stdin)$1)"; }
echo "| refine | elements | preprocess s | render s | total s | relative RMSE |"
echo "|---|---|---|---|---|---|"
for mode in "${modes[@]}"; do
  tag=${mode//:/-}
  extra=()
  [[ $mode == auto* ]] && { read -r -a extra <<< "${mode#auto}"; mode=auto; }
  t0=$(date +%s.%N)
  pre=$("$apps/qmcrad-preprocess/qmcrad-preprocess" "$scene" -o "$out/$tag.qsol" --paths "$paths" --refine "$mode" \
        "${extra[@]}" --json 2> /dev/null)
  t1=$(date +%s.%N)
  "$apps/qmcrad-render/qmcrad-render" "$scene" "$out/$tag.qsol" -o "$out/$tag.exr" --spp "$spp" --gather "$sr" > /dev/null
  t2=$(date +%s.%N)
  err=$("$apps/qmcrad-compare/qmcrad-compare" "$out/$tag.exr" "$ref" --metric relative_rmse --exclude-above 1 || true)
  python3 -c "import sys; a = sys.argv; t0, t1, t2 = map(float, a[3:6])
print('| %s | %s | %.2f | %.2f | %.2f | %.4f |' % (a[1], a[2], t1 - t0, t2 - t1, t2 - t0, float(a[6])))" \
    "$tag" "$(echo "$pre" | field "['elements']")" "$t0" "$t1" "$t2" "$err"
done
