#!/usr/bin/env bash
# The particle pass against plain Embree on closed halls of 10^2 .. 10^6 triangles
# (scripts/make_large_scene.py), then on the data scenes, in one run, 2 threads.
#   bench/particle_ceiling.sh [BUILD_DIR] [WORK_DIR]      (about 2 minutes)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build}"
work="${2:-$build/halls}"
mkdir -p "$work"
scenes=()
for size in 2e2 1e3 1e4 1e5 1e6; do
  [ -f "$work/hall-$size/scene.toml" ] || python3 "$root/scripts/make_large_scene.py" --triangles "$size" "$work/hall-$size" >/dev/null
  scenes+=("$work/hall-$size/scene.toml")
done
for name in cube office cornell-box teapot-box living-room; do scenes+=("$root/data/scenes/$name/scene.toml"); done
# Fewer paths on the large halls keep the run short: their rays cost 10x the small ones'.
"$build/bench/qmcrad-bench-particle" "${scenes[@]:0:3}" --paths 1000000
"$build/bench/qmcrad-bench-particle" "${scenes[@]:3:2}" --paths 300000 | tail -n +3
"$build/bench/qmcrad-bench-particle" "${scenes[@]:5}" --paths 1000000 | tail -n +3
