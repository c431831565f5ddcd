#!/usr/bin/env bash
# Two builds' particle and gather passes against each other, interleaved in one run: each
# case runs old, new, old, new, ... N times (default 5) and keeps each build's best
# seconds (the pass's own, from --json: no load or BVH time), so that a drift of the
# machine's speed hits both alike. Prints a Markdown table of the best seconds and
# new / old (below 1: the new build is faster). This machine's timings wander 10-20%
# between runs: only ratios from one run of this script are comparable.
#   bench/ab.sh OLD_BUILD NEW_BUILD [N] [FILTER]    (FILTER: run only the cases whose label holds it)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
old="${1:?usage: bench/ab.sh OLD_BUILD NEW_BUILD [N]}"
new="${2:?usage: bench/ab.sh OLD_BUILD NEW_BUILD [N]}"
n="${3:-5}"
filter="${4:-}"
S="$root/data/scenes"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

# seconds BUILD TOOL ARGS...: the pass's seconds of one run.
seconds() {
  local build=$1 tool=$2
  shift 2
  "$build/apps/$tool/$tool" "$@" --json > "$tmp/run.json" 2> /dev/null
  python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["seconds"])' "$tmp/run.json"
}

# case LABEL TOOL ARGS...
echo "| case | old s | new s | new / old |"
echo "|---|---:|---:|---:|"
case_() {
  local label=$1 tool=$2
  shift 2
  case $label in *"$filter"*) ;; *) return 0 ;; esac
  local best_old=inf best_new=inf t
  for _ in $(seq "$n"); do
    t=$(seconds "$old" "$tool" "$@")
    best_old=$(python3 -c "print(min(float('$best_old'), $t))")
    t=$(seconds "$new" "$tool" "$@")
    best_new=$(python3 -c "print(min(float('$best_new'), $t))")
  done
  python3 -c "print('| $label | %.3f | %.3f | %.3f |' % ($best_old, $best_new, $best_new / $best_old))"
}

pre=(qmcrad-preprocess)
# The particle pass: the default roulette walk on the 4 x 4 cube's furnace, the office
# (per triangle, truncated walks), the refined Cornell box (the pilot, then the elements),
# the element layout, and the living room's 44 lights.
case_ "particle: cube 4x4 furnace, roulette, 2^21 paths" "${pre[@]}" "$S/cube/scene.toml" --analytic --refine uniform:2 \
  --paths 2097152 --threads 2 -o "$tmp/a.sol"
case_ "particle: office, truncated, 10^6 paths" "${pre[@]}" "$S/office/scene.toml" --refine none --termination truncated \
  --paths 1000000 --threads 2 -o "$tmp/b.sol"
case_ "particle: cornell-box, auto refine, 2 10^6 paths" "${pre[@]}" "$S/cornell-box/scene.toml" --paths 2000000 --threads 2 \
  -o "$tmp/c.sol"
case_ "particle: cube 4x4, element layout, 2^21 paths" "${pre[@]}" "$S/cube/scene.toml" --analytic --refine uniform:2 \
  --layout element --paths 2097152 --threads 2 -o "$tmp/d.sol"
case_ "particle: living-room, roulette, 4 10^6 paths" "${pre[@]}" "$S/living-room/scene.toml" --refine none --paths 4000000 \
  --threads 2 -o "$tmp/e.sol"
# The gather pass on solutions of the new build, in each light choice.
"$new/apps/qmcrad-preprocess/qmcrad-preprocess" "$S/cornell-box/scene.toml" --paths 200000 --threads 2 -o "$tmp/cornell.sol" > /dev/null 2>&1
"$new/apps/qmcrad-preprocess/qmcrad-preprocess" "$S/office/scene.toml" --paths 200000 --threads 2 -o "$tmp/office.sol" > /dev/null 2>&1
"$new/apps/qmcrad-preprocess/qmcrad-preprocess" "$S/living-room/scene.toml" --paths 200000 --threads 2 -o "$tmp/living.sol" > /dev/null 2>&1
"$new/apps/qmcrad-preprocess/qmcrad-preprocess" "$root/bench/scenes/teapot-daylight.toml" --paths 100000 --threads 2 \
  -o "$tmp/teapot.sol" > /dev/null 2>&1
ren=(qmcrad-render)
for choice in all local stratified permutation; do
  case_ "gather: cornell-box 256^2, $choice" "${ren[@]}" "$S/cornell-box/scene.toml" "$tmp/cornell.sol" -o "$tmp/c.exr" \
    --width 256 --height 256 --spp 4 --gather 16 --light-choice "$choice" --threads 2
done
case_ "gather: office 256x192, auto" "${ren[@]}" "$S/office/scene.toml" "$tmp/office.sol" -o "$tmp/o.exr" --width 256 \
  --height 192 --spp 4 --gather 16 --threads 2
case_ "gather: living-room 256x192, auto (local)" "${ren[@]}" "$S/living-room/scene.toml" "$tmp/living.sol" -o "$tmp/l.exr" \
  --width 256 --height 192 --spp 4 --gather 16 --threads 2
case_ "gather: living-room 256x192, permutation" "${ren[@]}" "$S/living-room/scene.toml" "$tmp/living.sol" -o "$tmp/l.exr" \
  --width 256 --height 192 --spp 4 --gather 16 --light-choice permutation --threads 2
# Daylight (builds from 8adea98 on): a sky sampled per normal, each pixel's normal its own.
for choice in all local; do
  case_ "gather: teapot, CIE clear sky and sun, smooth, $choice" "${ren[@]}" "$root/bench/scenes/teapot-daylight.toml" \
    "$tmp/teapot.sol" -o "$tmp/t.exr" --crease-angle 60 --light-choice "$choice" --threads 2
done
