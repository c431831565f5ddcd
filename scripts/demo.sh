#!/usr/bin/env bash
# The same set-up as scripts/test.sh, then the newest tool that works end to end.
# Until the solver lands (issues 3-5) that is qmcrad-seq: it prints points of a scrambled
# Sobol sequence, then measures how the L2-star discrepancy of each sequence falls with N,
# writes the table to out/demo/discrepancy.txt and prints its path.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
qmcrad_install_deps
qmcrad_build

seq_tool="$QMCRAD_BUILD_DIR/apps/qmcrad-seq/qmcrad-seq"
out_dir="$QMCRAD_ROOT/out/demo"
mkdir -p "$out_dir"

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
