#!/usr/bin/env bash
# package.bash_completion COMPLETION PREPROCESS RENDER SEQ_DIR: what the completion offers.
set -euo pipefail
completion=$1 pre=$2 ren=$3
export PATH=$4:$PATH  # qmcrad-seq, for the sequence names
# shellcheck disable=SC1090
source "$completion"
offer() {  # offer WORD...: the completion of the last word
  COMP_WORDS=("$@")
  COMP_CWORD=$(($# - 1))
  COMPREPLY=()
  _qmcrad_tool
  echo "${COMPREPLY[*]}"
}
expect() {  # expect WANT GOT WHAT
  if [ "$1" != "$2" ]; then echo "completion of $3: '$2', not '$1'" >&2; exit 1; fi
}
expect "--paths" "$(offer "$pre" --pa)" "--pa"
expect "truncated roulette hybrid discrete" "$(offer "$pre" --termination "")" "--termination"
expect "auto all local stratified permutation" "$(offer "$ren" --light-choice "")" "--light-choice"
expect "sobol sobol-owen sobol-shift" "$(offer "$pre" --sequence sob)" "--sequence sob"
# After an option that takes a file, and for a positional: file names.
dir=$(mktemp -d)
touch "$dir/room.toml"
expect "$dir/room.toml" "$(offer "$pre" "$dir/ro")" "a positional"
rm -rf "$dir"
echo "bash completion: options, listed values, sequence names and files"
