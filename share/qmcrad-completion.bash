# bash completion for qmcrad's tools (installed as share/bash-completion/completions/<tool>).
# The options come from the tool's own --help, so they are never out of date: after an
# option whose help lists its values (TEXT:{a,b,c}) those values, after --sequence the
# names of qmcrad-seq --list, after --camera nothing to guess, else file names.
_qmcrad_tool() {
  local cur=${COMP_WORDS[COMP_CWORD]} prev=""
  [ "$COMP_CWORD" -gt 0 ] && prev=${COMP_WORDS[COMP_CWORD - 1]}
  local tool=${COMP_WORDS[0]} help
  help=$("$tool" --help 2>/dev/null) || return 0
  if [[ $prev == --* ]]; then
    local line values
    # The option's own line: "  -o,--output TEXT ...", "  --layout TEXT:{path,element}=path".
    line=$(printf '%s\n' "$help" | grep -E -- "^ *(-[A-Za-z],)?${prev}( |$)" | head -n 1)
    if [[ $line =~ \{([^}]*)\} ]]; then
      values=${BASH_REMATCH[1]//,/ }
      mapfile -t COMPREPLY < <(compgen -W "$values" -- "$cur")
      return 0
    fi
    if [[ $prev == --sequence || $prev == --sequences ]]; then
      local seq=qmcrad-seq
      [[ $tool == */* ]] && seq=${tool%/*}/qmcrad-seq
      [ -x "$seq" ] || seq=$(command -v qmcrad-seq 2>/dev/null) || return 0
      mapfile -t COMPREPLY < <(compgen -W "$("$seq" --list | awk '{print $1}')" -- "$cur")
      return 0
    fi
  fi
  if [[ $cur == -* ]]; then
    local opts
    opts=$(printf '%s\n' "$help" | grep -oE -- '(^|[ ,])--?[A-Za-z][A-Za-z0-9-]*' | sed 's/^[ ,]//' | sort -u)
    mapfile -t COMPREPLY < <(compgen -W "$opts" -- "$cur")
    return 0
  fi
  mapfile -t COMPREPLY < <(compgen -f -- "$cur")
}
complete -o filenames -o bashdefault -F _qmcrad_tool \
  qmcrad-seq qmcrad-mesh qmcrad-preprocess qmcrad-render qmcrad-compare qmcrad-study qmcrad-view
