#!/usr/bin/env bash
# Builds what bench/peer/radiance_grid.py needs of Radiance (rtrace, oconv, xform, ies2rad;
# gendaylit and gensky for the daylight references; gendaymtx, rcontrib, dctimestep and
# rmtxop for the annual one)
# from a checkout of NREL's source (https://github.com/NREL/Radiance), headless, with CMake:
#   bench/peer/build_radiance.sh SRC [BUILD]      (BUILD defaults to SRC/build)
# and prints the bin directory to give as radiance_grid.py --radiance. A few minutes on 2
# cores. Radiance's CMake installs its man pages from doc/man: an empty one is made when
# the checkout has none.
set -euo pipefail
src=${1:?usage: build_radiance.sh SRC [BUILD]}
build=${2:-$src/build}
[ -f "$src/CMakeLists.txt" ] || { echo "build_radiance.sh: $src is not a Radiance source tree" >&2; exit 2; }
mkdir -p "$src/doc/man"
cmake -S "$src" -B "$build" -DBUILD_HEADLESS=ON -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j "$(nproc)" --target rtrace oconv xform ies2rad gendaylit gensky gendaymtx rcontrib dctimestep rmtxop \
  >/dev/null
echo "$build/bin"
