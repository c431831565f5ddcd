#!/usr/bin/env bash
# Everything a fresh Debian bookworm machine needs to pass the tests: packages, the format
# check, build, the readers' fuzzing (when clang can), ctest.
# Exits non-zero on any failure.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
qmcrad_install_deps
qmcrad_install_test_tools
if command -v clang-format >/dev/null; then
  qmcrad_log "checking the sources' format (.clang-format)"
  bash "$QMCRAD_ROOT/scripts/check_format.sh"
else
  qmcrad_log "warning: no clang-format: the format check is skipped"
fi
qmcrad_build
qmcrad_log "running the tests"
# The readers' fuzzing first (when clang can build it), so that the suite's summary is last.
if qmcrad_have_fuzzer; then
  qmcrad_fuzz
else
  qmcrad_log "warning: clang++ cannot build libFuzzer harnesses here: the readers' fuzzing is skipped (fuzz_replay.* still runs the seeds)"
fi
ctest --test-dir "$QMCRAD_BUILD_DIR" --output-on-failure -j "$(nproc)" --timeout 600
