#!/usr/bin/env bash
# The README's two commands as a new user meets them: a bare Debian bookworm root file
# system (mmdebstrap's "apt" variant: apt and what it needs, nothing else), a clone of this
# repository's committed HEAD inside it, then `bash scripts/test.sh` and `bash
# scripts/demo.sh` in a chroot, each of which must install every package it uses. A package
# missing from scripts/common.sh fails here even when this machine has it.
#
#   scripts/fresh-system.sh [--no-demo] [--keep] [--dir DIR]      (as root; about 15 minutes)
#
# Apt sources are this machine's own (bookworm, its updates and security suites). Logs and
# the root file system go to DIR (default ${TMPDIR:-/tmp}/qmcrad-fresh-system); the root
# file system is removed at the end unless --keep. Each step prints its time; a failing
# step prints the end of its log and the script exits 1. .ci/run calls it on every landing.
set -euo pipefail

demo=1 keep=0
dir=${TMPDIR:-/tmp}/qmcrad-fresh-system
while [ $# -gt 0 ]; do
  case $1 in
    --no-demo) demo=0 ;;
    --keep) keep=1 ;;
    --dir) dir=${2:?--dir needs a directory}; shift ;;
    -h|--help) sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "fresh-system: error: unknown argument '$1' (--no-demo, --keep, --dir DIR)" >&2; exit 3 ;;
  esac
  shift
done

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
root=$dir/root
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
  local m
  for m in dev/pts dev/shm dev proc sys; do
    if mountpoint -q "$root/$m" 2>/dev/null; then umount -l "$root/$m" || true; fi
  done
}
finish() {
  unmount_all
  if [ $keep -eq 0 ]; then rm -rf "$root"; fi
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

# in_chroot COMMAND: a login-free, clean environment, as a new user's shell would have.
in_chroot() {
  chroot "$root" /usr/bin/env -i HOME=/root PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
    LANG=C.UTF-8 "$@"
}

unmount_all
rm -rf "$root"
mkdir -p "$dir"
t_start=$SECONDS
step bootstrap mmdebstrap --variant=apt --include=ca-certificates,git bookworm "$root" "$sources"
cp /etc/resolv.conf "$root/etc/resolv.conf"
# This machine's own certificate authorities (a TLS-inspecting proxy's, say), as its
# resolv.conf: without them npm cannot reach its registry from the chroot, where a new
# user's machine, on the same network, would have them.
if compgen -G "/usr/local/share/ca-certificates/*.crt" >/dev/null; then
  mkdir -p "$root/usr/local/share/ca-certificates"
  cp /usr/local/share/ca-certificates/*.crt "$root/usr/local/share/ca-certificates/"
  in_chroot update-ca-certificates >/dev/null 2>&1 || true
fi
mount -t proc proc "$root/proc"
mount --rbind /sys "$root/sys" && mount --make-rslave "$root/sys"
mount --rbind /dev "$root/dev" && mount --make-rslave "$root/dev"
step clone git clone -q "$repo" "$root/src"
echo "fresh-system: testing $(git -C "$root/src" log -1 --format='%h %s' | cut -c1-72)"
step test in_chroot CI=true bash -c 'cd /src && bash scripts/test.sh'
# ctest's summary, for the reader and for CI's log.
grep -E 'tests passed|tests failed|Total Test time' "$dir/test.log" || true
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
echo "fresh-system: the README's commands pass on a new bookworm system ($((SECONDS - t_start)) s)"
