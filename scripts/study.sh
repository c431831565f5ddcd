#!/usr/bin/env bash
# Reproduces docs/RESULTS.md's measurements: installs the build packages and gnuplot,
# builds, and runs the studies into docs/results/ (about 30 minutes on 2 cores, and 45 more
# for refine's references).
#   scripts/study.sh [analytic|termination|render|open-box|large|refine ...]   (default: all)
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
QMCRAD_PACKAGES+=(gnuplot-nox)
qmcrad_install_deps
qmcrad_build
study=$QMCRAD_BUILD_DIR/apps/qmcrad-study/qmcrad-study
out=$QMCRAD_ROOT/docs/results
cd "$QMCRAD_ROOT"
modes=("$@")
[ ${#modes[@]} -gt 0 ] || modes=(analytic termination render open-box large refine)
for mode in "${modes[@]}"; do
  qmcrad_log "qmcrad-study $mode"
  case $mode in
    analytic) "$study" analytic --paths 1000,10000,100000,1000000 --replicates 5 -o "$out/analytic" ;;
    termination) "$study" termination --replicates 5 -o "$out/termination" ;;
    render) "$study" render -o "$out/render" ;;
    open-box) "$study" analytic --scenes data/scenes/cornell-box-8x8/scene.toml --sequences lcg,sobol \
                --terminations truncated --replicates 3 -o "$out/open-box" ;;
    large) python3 bench/large_scenes.py --build "$QMCRAD_BUILD_DIR" ;;
    refine)  # each scene's reference on a uniform level fine for its triangles
      for spec in "cornell-box 5" "office 4" "living-room 2"; do
        set -- $spec
        "$study" refine --scenes "data/scenes/$1/scene.toml" --reference-paths 20000000 --reference-spp 256 \
          --reference-gather 16 --reference-level "$2" -o "$out/refine/$1"
      done ;;
    *) echo "study.sh: error: unknown study '$mode' (analytic, termination, render, open-box, large, refine)" >&2; exit 3 ;;
  esac
done
