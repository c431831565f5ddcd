#!/usr/bin/env bash
# Everything a fresh Debian bookworm machine needs to pass the tests: packages, build, ctest.
# Exits non-zero on any failure.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
qmcrad_install_deps
qmcrad_install_test_tools
qmcrad_build
qmcrad_log "running the tests"
ctest --test-dir "$QMCRAD_BUILD_DIR" --output-on-failure -j "$(nproc)" --timeout 600
