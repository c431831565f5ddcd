#!/usr/bin/env bash
# The walks compared in the analytic furnace (exact L everywhere), 10^6 paths, 2 threads:
# per scene x walk x sequence, the area-weighted RMS error of L, the particle pass's
# seconds, rays per path and error^2 x seconds (lower is better: the seconds to a given
# error are proportional to it). Prints Markdown tables (docs/RESULTS.md section 7).
#   bench/walks.sh [BUILD_DIR]           walks x sequences on the paper's four scenes and the 4 x 4 cube
#   bench/walks.sh [BUILD_DIR] levels    the QMC gain against element count (the cube, uniform:0..4)
#   bench/walks.sh [BUILD_DIR] rho       the 4 x 4 cube at rho = 0.8 and 0.95
#   bench/walks.sh [BUILD_DIR] every     every sequence of the catalogue, the 4 x 4 cube
#   bench/walks.sh [BUILD_DIR] cornell   the Cornell box's own materials at 736 elements, against
#                                        a reference of 3.2e7 roulette Owen-scrambled Sobol paths
#   bench/walks.sh [BUILD_DIR] layouts   roulette walks in the path and element layouts (--layout), the
#                                        4 x 4 cube, the paper's furnaces, and the cube at 12 .. 3072 elements
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build}"
mode="${2:-walks}"
pre="$build/apps/qmcrad-preprocess/qmcrad-preprocess"
cmp="$build/apps/qmcrad-compare/qmcrad-compare"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

# run LABEL SCENE REFINE WALK SEQUENCE [OPTIONS...]; WALK hybridW sets --weight-window W.
# REFERENCE (a solution file) replaces the analytic furnace by the scene's own materials.
REFERENCE=""
run() {
  local label=$1 scene=$2 refine=$3 walk=$4 sequence=$5
  shift 5
  local opts=(--termination "$walk")
  case $walk in hybrid?*) opts=(--termination hybrid --weight-window "${walk#hybrid}") ;; esac
  local setting=(--analytic) against=(--analytic)
  if [ -n "$REFERENCE" ]; then setting=(); against=("$REFERENCE"); fi
  "$pre" "$root/data/scenes/$scene/scene.toml" "${setting[@]}" --refine "$refine" --sequence "$sequence" --paths 1000000 \
    --threads 2 -o "$tmp/w.qsol" "${opts[@]}" "$@" --json > "$tmp/run.json"
  "$cmp" "$tmp/w.qsol" "${against[@]}" --json > "$tmp/cmp.json"
  python3 - "$label" "$walk" "$sequence" "$tmp/run.json" "$tmp/cmp.json" <<'PY'
import json, sys
label, walk, seq, run, cmp = sys.argv[1:]
d, c = json.load(open(run)), json.load(open(cmp))
e, s = c["rmse_area"], d["seconds"]
print("| %s | %s | %s | %.3e | %.3f | %.2f | %.3e |" % (label, walk, seq, e, s, d["rays"] / d["paths"], e * e * s))
PY
}

echo "| scene | walk | sequence | RMS error of L | seconds | rays/path | error² × s |"
echo "|---|---|---|---:|---:|---:|---:|"
walks="truncated roulette hybrid0.1 hybrid0.3 discrete"
case $mode in
  walks)
    for scene in cube office living-room teapot-box; do
      for w in $walks; do for s in sobol sobol-owen halton random; do run "$scene" "$scene" none "$w" "$s"; done; done
    done
    for w in $walks; do for s in sobol sobol-owen halton random; do run "cube 4x4" cube uniform:2 "$w" "$s"; done; done ;;
  levels)
    for level in 0 1 2 3 4; do
      for w in roulette truncated; do for s in sobol halton sobol-owen random; do run "cube L$level" cube "uniform:$level" "$w" "$s"; done; done
    done ;;
  rho)
    for rho in 0.8 0.95; do
      for w in $walks; do for s in sobol random; do run "cube 4x4, rho $rho" cube uniform:2 "$w" "$s" --analytic-reflectance "$rho"; done; done
    done ;;
  every)
    for s in $("$build/apps/qmcrad-seq/qmcrad-seq" --list | awk '{print $1}'); do
      for w in roulette truncated; do run "cube 4x4" cube uniform:2 "$w" "$s"; done
    done ;;
  cornell)
    REFERENCE="$tmp/reference.qsol"
    "$pre" "$root/data/scenes/cornell-box/scene.toml" --refine uniform:2 --sequence sobol-owen --seed 99 --paths 32000000 \
      --threads 2 -o "$REFERENCE" > /dev/null
    for w in $walks; do for s in sobol sobol-owen halton random; do run "cornell-box" cornell-box uniform:2 "$w" "$s"; done; done ;;
  layouts)
    for layout in path element; do
      for s in sobol sobol-owen halton random; do run "cube 4x4, $layout" cube uniform:2 roulette "$s" --layout "$layout"; done
    done
    for scene in office living-room teapot-box; do
      for layout in path element; do
        for s in sobol sobol-owen random; do run "$scene, $layout" "$scene" none roulette "$s" --layout "$layout"; done
      done
    done
    for level in 0 1 3 4; do
      for layout in path element; do
        for s in sobol sobol-owen random; do run "cube L$level, $layout" cube "uniform:$level" roulette "$s" --layout "$layout"; done
      done
    done ;;
  *) echo "bench/walks.sh: error: unknown mode '$mode' (walks, levels, rho, every, cornell, layouts)" >&2; exit 3 ;;
esac
