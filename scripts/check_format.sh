#!/usr/bin/env bash
# The C++ sources against .clang-format: lists the files clang-format would change and
# exits 1 if any. scripts/test.sh runs it when clang-format is present.
#   scripts/check_format.sh            check
#   scripts/check_format.sh --fix      reformat in place
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
mapfile -t files < <(find apps bench examples fuzz lib* python tests -name '*.cpp' -o -name '*.hpp' | grep -v '/fixtures/' | sort)
if [ "${1:-}" = "--fix" ]; then
  clang-format -i "${files[@]}"
  exit 0
fi
bad=()
for f in "${files[@]}"; do
  if ! clang-format --dry-run --Werror "$f" >/dev/null 2>&1; then bad+=("$f"); fi
done
if [ ${#bad[@]} -gt 0 ]; then
  printf 'qmcrad: error: %d file(s) differ from .clang-format (scripts/check_format.sh --fix):\n' "${#bad[@]}" >&2
  printf '  %s\n' "${bad[@]}" >&2
  exit 1
fi
echo "format: ${#files[@]} files match .clang-format"
