#!/usr/bin/env bash
# The same set-up as scripts/test.sh, then the newest tools that work end to end. Until
# the solver lands (issues 4-5): qmcrad-mesh checks the Cornell box and the office, and
# qmcrad-seq prints points of a scrambled Sobol sequence and measures how the L2-star
# discrepancy of each sequence falls with N; the table goes to out/demo/discrepancy.txt.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
qmcrad_install_deps
qmcrad_build

seq_tool="$QMCRAD_BUILD_DIR/apps/qmcrad-seq/qmcrad-seq"
mesh_tool="$QMCRAD_BUILD_DIR/apps/qmcrad-mesh/qmcrad-mesh"
out_dir="$QMCRAD_ROOT/out/demo"
mkdir -p "$out_dir"

echo
# Exit 1 (warnings) is expected for the Cornell box: it is open at the front, as published.
"$mesh_tool" check "$QMCRAD_ROOT/data/scenes/cornell-box/scene.toml" --verbose || [ $? -eq 1 ]
echo
"$mesh_tool" check "$QMCRAD_ROOT/data/scenes/office/scene.toml"

echo
echo "First 8 points of Owen-scrambled Sobol in 4 dimensions (seed 1):"
"$seq_tool" --sequence sobol-owen --seed 1 --dims 4 --count 8

table="$out_dir/discrepancy.txt"
{
  echo "L2-star discrepancy in 4 dimensions (lower is more uniform)"
  printf '%-12s' sequence
  for n in 256 1024 4096; do printf ' %14s' "N=$n"; done
  echo
  for s in random lcg icg halton halton-owen faure sobol sobol-owen; do
    printf '%-12s' "$s"
    for n in 256 1024 4096; do printf ' %14.6e' "$("$seq_tool" --sequence "$s" --seed 1 --dims 4 --count "$n" --discrepancy l2star)"; done
    echo
  done
} > "$table"
echo
cat "$table"
echo
echo "qmcrad demo: wrote $table"
