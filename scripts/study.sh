#!/usr/bin/env bash
# Reproduces docs/RESULTS.md's measurements: installs the build packages and gnuplot,
# builds, and runs the three studies into docs/results/ (about 30 minutes on 2 cores).
#   scripts/study.sh [analytic|termination|render|open-box|large ...]   (default: all)
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
QMCRAD_PACKAGES+=(gnuplot-nox)
qmcrad_install_deps
qmcrad_build
study=$QMCRAD_BUILD_DIR/apps/qmcrad-study/qmcrad-study
out=$QMCRAD_ROOT/docs/results
cd "$QMCRAD_ROOT"
modes=("$@")
[ ${#modes[@]} -gt 0 ] || modes=(analytic termination render open-box large)
for mode in "${modes[@]}"; do
  qmcrad_log "qmcrad-study $mode"
  case $mode in
    analytic) "$study" analytic --paths 1000,10000,100000,1000000 --replicates 5 -o "$out/analytic" ;;
    termination) "$study" termination --replicates 5 -o "$out/termination" ;;
    render) "$study" render -o "$out/render" ;;
    open-box) "$study" analytic --scenes data/scenes/cornell-box-8x8/scene.toml --sequences lcg,sobol \
                --terminations truncated --replicates 3 -o "$out/open-box" ;;
    large) python3 bench/large_scenes.py --build "$QMCRAD_BUILD_DIR" ;;
    *) echo "study.sh: error: unknown study '$mode' (analytic, termination, render, open-box, large)" >&2; exit 3 ;;
  esac
done
