#!/usr/bin/env bash
# The README's two commands as a new user meets them: a bare Debian bookworm root file
# system (mmdebstrap's "apt" variant: apt and what it needs, nothing else), a clone of this
# repository's committed HEAD inside it, then `bash scripts/test.sh` and `bash
# scripts/demo.sh` in a chroot, each of which must install every package it uses. A package
# missing from scripts/common.sh fails here even when this machine has it.
#
# Then the Debian package: scripts/package.sh makes the .deb in the same chroot, and a
# second bare bookworm installs it with `apt-get install ./qmcrad_*.deb` (Debian's packages
# only) and uses it as a new user would, from the installed paths alone: the tools solve and
# render a data scene, the man pages and bash completion are there, `import qmcrad` renders
# the same image, and examples/solve_and_render builds with find_package(qmcrad) against
# /usr and computes the tools' image to the bit.
#
#   scripts/fresh-system.sh [--no-test] [--no-demo] [--no-package] [--keep] [--dir DIR]
#                                                   (as root; about 25 minutes)
#
# Apt sources are this machine's own (bookworm, its updates and security suites). Logs and
# the root file system go to DIR (default ${TMPDIR:-/tmp}/qmcrad-fresh-system); the root
# file system is removed at the end unless --keep. Each step prints its time; a failing
# step prints the end of its log and the script exits 1. .ci/run calls it on every landing.
set -euo pipefail

demo=1 keep=0 test=1 package=1
dir=${TMPDIR:-/tmp}/qmcrad-fresh-system
while [ $# -gt 0 ]; do
  case $1 in
    --no-demo) demo=0 ;;
    --no-test) test=0 ;;
    --no-package) package=0 ;;
    --keep) keep=1 ;;
    --dir) dir=${2:?--dir needs a directory}; shift ;;
    -h|--help) sed -n '2,22p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "fresh-system: error: unknown argument '$1' (--no-test, --no-demo, --no-package, --keep, --dir DIR)" >&2; exit 3 ;;
  esac
  shift
done

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
root=$dir/root
root2=$dir/root-package
[ "$(id -u)" -eq 0 ] || { echo "fresh-system: error: needs root (mmdebstrap and chroot)" >&2; exit 1; }
if [ -n "$(git -C "$repo" status --porcelain --untracked-files=no)" ]; then
  echo "fresh-system: note: uncommitted changes are not tested: the check clones HEAD" >&2
fi

sources=/etc/apt/sources.list.d/debian.sources
[ -f "$sources" ] || sources=/etc/apt/sources.list
[ -f "$sources" ] || { echo "fresh-system: error: no apt sources on this machine to copy" >&2; exit 1; }

if ! command -v mmdebstrap >/dev/null; then
  echo "fresh-system: installing mmdebstrap" >&2
  apt-get update -q >/dev/null
  DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends mmdebstrap >/dev/null
fi

unmount_all() {
  local m r
  for r in "$root" "$root2"; do
    for m in dev/pts dev/shm dev proc sys; do
      if mountpoint -q "$r/$m" 2>/dev/null; then umount -l "$r/$m" || true; fi
    done
  done
}
finish() {
  unmount_all
  if [ $keep -eq 0 ]; then rm -rf "$root" "$root2"; fi
}
trap finish EXIT

# step NAME COMMAND...: runs COMMAND with its output in DIR/NAME.log; on failure prints
# the log's last lines and exits 1.
step() {
  local name=$1 t0=$SECONDS; shift
  if "$@" >"$dir/$name.log" 2>&1; then
    echo "fresh-system: $name ok ($((SECONDS - t0)) s)"
  else
    echo "fresh-system: $name FAILED after $((SECONDS - t0)) s; the end of $dir/$name.log:"
    tail -n 40 "$dir/$name.log"
    exit 1
  fi
}

# in_chroot COMMAND: a login-free, clean environment, as a new user's shell would have;
# in_root2 the same in the second (the package's) root.
in_chroot() {
  chroot "$root" /usr/bin/env -i HOME=/root PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
    LANG=C.UTF-8 "$@"
}
in_root2() {
  chroot "$root2" /usr/bin/env -i HOME=/root PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
    LANG=C.UTF-8 DEBIAN_FRONTEND=noninteractive "$@"
}

# bootstrap ROOT PACKAGES: a bare bookworm (apt and what it needs, and PACKAGES, comma
# separated) with this machine's resolver and certificate authorities (a TLS-inspecting
# proxy's, say: without them npm cannot reach its registry from the chroot, where a new
# user's machine, on the same network, would have them).
bootstrap() {
  local r=$1
  mmdebstrap --variant=apt --include="$2" bookworm "$r" "$sources" || return 1
  cp /etc/resolv.conf "$r/etc/resolv.conf"
  if compgen -G "/usr/local/share/ca-certificates/*.crt" >/dev/null; then
    mkdir -p "$r/usr/local/share/ca-certificates"
    cp /usr/local/share/ca-certificates/*.crt "$r/usr/local/share/ca-certificates/"
    chroot "$r" update-ca-certificates >/dev/null 2>&1 || true
  fi
  mount -t proc proc "$r/proc"
  mount --rbind /sys "$r/sys" && mount --make-rslave "$r/sys"
  mount --rbind /dev "$r/dev" && mount --make-rslave "$r/dev"
}

unmount_all
rm -rf "$root" "$root2"
mkdir -p "$dir"
t_start=$SECONDS
step bootstrap bootstrap "$root" ca-certificates,git
step clone git clone -q "$repo" "$root/src"
echo "fresh-system: testing $(git -C "$root/src" log -1 --format='%h %s' | cut -c1-72)"
if [ $test -eq 1 ]; then
  step test in_chroot CI=true bash -c 'cd /src && bash scripts/test.sh'
  # ctest's summary, for the reader and for CI's log.
  grep -E 'tests passed|tests failed|Total Test time' "$dir/test.log" || true
fi
if [ $demo -eq 1 ]; then
  step demo in_chroot bash -c 'cd /src && bash scripts/demo.sh'
  # The demo's promise: an image written and its path printed.
  image=$(sed -n 's/^qmcrad demo: rendered \([^ ]*\).*/\1/p' "$dir/demo.log" | tail -n 1)
  if [ -z "$image" ] || [ ! -s "$root$image" ]; then
    echo "fresh-system: the demo printed no image path, or the image '$image' is missing or empty"
    exit 1
  fi
  echo "fresh-system: the demo wrote $image ($(stat -c %s "$root$image") bytes)"
fi
if [ $package -eq 1 ]; then
  step package in_chroot bash -c 'cd /src && bash scripts/package.sh'
  deb=$(sed -n 's/^qmcrad package: //p' "$dir/package.log" | tail -n 1)
  [ -n "$deb" ] && [ -s "$root$deb" ] || { echo "fresh-system: scripts/package.sh printed no .deb, or it is missing"; exit 1; }
  echo "fresh-system: the package is $(basename "$deb") ($(stat -c %s "$root$deb") bytes)"
  # No git here: only what the package itself pulls in.
  step bootstrap-package bootstrap "$root2" ca-certificates
  mkdir -p "$root2/tmp/qmcrad"
  cp "$root$deb" "$root2/tmp/qmcrad/"
  cp -r "$root/src/examples/solve_and_render" "$root2/tmp/qmcrad/example"
  cp "$root/src/scripts/check_package.sh" "$root2/tmp/qmcrad/"
  step install-package in_root2 bash -c 'apt-get update -q && apt-get install -y -q --no-install-recommends /tmp/qmcrad/qmcrad_*.deb'
  step use-package in_root2 bash /tmp/qmcrad/check_package.sh
  grep '^check-package:' "$dir/use-package.log" || true
fi
done=()
[ $test -eq 1 ] && done+=("scripts/test.sh")
[ $demo -eq 1 ] && done+=("scripts/demo.sh")
[ $package -eq 1 ] && done+=("the .deb installed and used")
echo "fresh-system: passed on a new bookworm system: ${done[*]:-nothing was asked} ($((SECONDS - t_start)) s)"
