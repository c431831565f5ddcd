#!/usr/bin/env bash
# The Debian package: a shared-library build for /usr (build-deb/, apart from the test
# build), then `cpack -G DEB`; prints the .deb's path. Installs what it needs (the build's
# packages, help2man for the man pages, dpkg-dev and file for dpkg-shlibdeps).
#
#   scripts/package.sh            -> out/qmcrad_<version>_<arch>.deb
#   sudo apt-get install ./out/qmcrad_*.deb
#
# The viewer's page goes in when its npm modules are there (scripts/test.sh installs them
# in build/viewer/node_modules); without them the package has every tool but the page.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
QMCRAD_PACKAGES+=(help2man dpkg-dev file)  # file: CPack reads the binaries with it
qmcrad_install_deps
deb_build=${QMCRAD_DEB_BUILD_DIR:-$QMCRAD_ROOT/build-deb}
modules=$QMCRAD_BUILD_DIR/viewer/node_modules
args=(-DBUILD_SHARED_LIBS=ON -DCMAKE_INSTALL_PREFIX=/usr -DCMAKE_BUILD_TYPE=RelWithDebInfo
      -DQMCRAD_BUILD_TESTS=OFF -DQMCRAD_BUILD_BENCH=OFF)
[ -d "$modules/three" ] && args+=(-DQMCRAD_VIEWER_MODULES="$modules")
qmcrad_log "configuring $deb_build (shared libraries, prefix /usr)"
cmake -S "$QMCRAD_ROOT" -B "$deb_build" -G Ninja "${args[@]}" >/dev/null
qmcrad_log "building"
cmake --build "$deb_build" -j "$(nproc)"
mkdir -p "$QMCRAD_ROOT/out"
qmcrad_log "cpack -G DEB"
(cd "$deb_build" && cpack -G DEB -B "$QMCRAD_ROOT/out" >/dev/null)
rm -rf "$QMCRAD_ROOT/out/_CPack_Packages"
deb=$(ls -t "$QMCRAD_ROOT"/out/qmcrad_*.deb | head -n 1)
echo "qmcrad package: $deb"
