#!/usr/bin/env bash
# What a new user does with the installed Debian package (scripts/fresh-system.sh runs it in
# a bare bookworm after `apt-get install ./qmcrad_*.deb`), from the installed paths alone:
#   - the tools on PATH solve and render a data scene from /usr/share/qmcrad/scenes;
#   - every tool has its man page and bash completion, and --version;
#   - python3 imports qmcrad and renders the tools' image to the bit;
#   - a C++ program (examples/solve_and_render, in /tmp/qmcrad/example) builds with
#     find_package(qmcrad) and with pkg-config, and computes the tools' image to the bit.
# The compiler, cmake and pkg-config are installed for that last step only (Debian's).
# Prints "check-package: ..." lines; exits non-zero at the first failure.
set -euo pipefail
say() { echo "check-package: $*"; }
work=$(mktemp -d)
scene=/usr/share/qmcrad/scenes/cornell-box/scene.toml

for tool in qmcrad-seq qmcrad-mesh qmcrad-preprocess qmcrad-render qmcrad-compare qmcrad-study qmcrad-view; do
  command -v "$tool" >/dev/null || { say "$tool is not on PATH"; exit 1; }
  "$tool" --version | grep -q "^$tool [0-9]" || { say "$tool --version"; exit 1; }
  [ -s "/usr/share/man/man1/$tool.1.gz" ] || { say "no man page for $tool"; exit 1; }
  zcat "/usr/share/man/man1/$tool.1.gz" | grep -q '^\.SH "\{0,1\}EXIT STATUS' || { say "$tool's man page has no EXIT STATUS"; exit 1; }
  [ -s "/usr/share/bash-completion/completions/$tool" ] || { say "no bash completion for $tool"; exit 1; }
done
say "7 tools on PATH, each with --version, a man page and bash completion"
words=$(bash -c 'source /usr/share/bash-completion/completions/qmcrad-preprocess
  COMP_WORDS=(qmcrad-preprocess --termination ""); COMP_CWORD=2; _qmcrad_tool; echo "${COMPREPLY[*]}"')
[ "$words" = "truncated roulette hybrid discrete" ] || { say "completion of --termination gave '$words'"; exit 1; }
say "bash completes qmcrad-preprocess --termination to: $words"

rc=0
qmcrad-mesh check "$scene" >/dev/null || rc=$?
[ $rc -le 1 ] || { say "qmcrad-mesh check exited $rc (0 clean, 1 warnings)"; exit 1; }
qmcrad-preprocess "$scene" --paths 100000 -o "$work/box.qrs"
qmcrad-render "$scene" "$work/box.qrs" --spp 4 -o "$work/tools.exr" -o "$work/tools.png"
[ -s "$work/tools.png" ] || { say "qmcrad-render wrote no image"; exit 1; }
say "qmcrad-preprocess and qmcrad-render solved and rendered $scene"

python3 - "$scene" "$work" <<'PY'
import sys, qmcrad
scene, work = sys.argv[1], sys.argv[2]
assert qmcrad.__file__.startswith("/usr/lib/python3/dist-packages/"), qmcrad.__file__
s = qmcrad.load_scene(scene)
image, _ = qmcrad.render(s, qmcrad.solve(s, paths=100000), spp=4)
qmcrad.write_image(image, work + "/python.exr")
print("check-package: python3 imports qmcrad", qmcrad.__version__, "from", qmcrad.__file__)
PY
qmcrad-compare "$work/python.exr" "$work/tools.exr" --fail 0 --warn 0 >/dev/null
say "the Python module's image equals the tools'"

apt-get install -y -q --no-install-recommends g++ cmake make pkg-config >/dev/null
cmake -S /tmp/qmcrad/example -B "$work/example" -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build "$work/example" >/dev/null
"$work/example/solve_and_render" "$scene" "$work/example.exr" 100000 4 | sed 's/^/check-package:   /'
qmcrad-compare "$work/example.exr" "$work/tools.exr" --fail 0 --warn 0 >/dev/null
say "examples/solve_and_render, built with find_package(qmcrad) against /usr, computes the tools' image"
# shellcheck disable=SC2046
g++ -std=c++20 -O2 /tmp/qmcrad/example/main.cpp -o "$work/pc_example" $(pkg-config --cflags --libs qmcrad)
"$work/pc_example" "$scene" "$work/pc.exr" 100000 4 >/dev/null
qmcrad-compare "$work/pc.exr" "$work/tools.exr" --fail 0 --warn 0 >/dev/null
say "and built with pkg-config, the same"
rm -rf "$work"
