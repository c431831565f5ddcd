# Shared by scripts/test.sh and scripts/demo.sh: install the Debian packages the build
# needs (only when some are missing), then configure and build. Source it; do not run it.
set -euo pipefail

QMCRAD_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
QMCRAD_BUILD_DIR=${QMCRAD_BUILD_DIR:-$QMCRAD_ROOT/build}

# Every package the build and the tests use (docs/DEPENDENCIES.md says what each is for).
QMCRAD_PACKAGES=(
  build-essential cmake ninja-build pkg-config
  libboost-dev libcli11-dev libtomlplusplus-dev
  libembree-dev libtbb-dev libcgal-dev libgmp-dev libmpfr-dev
  nlohmann-json3-dev libtinygltf-dev libopenimageio-dev libopencolorio-dev
  # libopenimageio-dev's CMake config imports iconvert, idiff, ... and fails when they are absent.
  openimageio-tools
  libgtest-dev libbenchmark-dev
  libopenmpi-dev openmpi-bin
  # scripts/make_scenes.py and make_large_scene.py, and the tests that run them.
  python3
)

qmcrad_log() { printf '==> %s\n' "$*" >&2; }

qmcrad_install_deps() {
  local missing=() p
  for p in "${QMCRAD_PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
  done
  if [ ${#missing[@]} -eq 0 ]; then
    qmcrad_log "all ${#QMCRAD_PACKAGES[@]} build packages present"
    return
  fi
  qmcrad_log "installing: ${missing[*]}"
  local sudo=()
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "qmcrad: error: need root (or sudo) to install: ${missing[*]}" >&2; exit 1; }
    sudo=(sudo)
  fi
  "${sudo[@]}" apt-get update -q
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
}

# What the tests add to the build packages: Node.js and npm (the Khronos glTF validator,
# from the npm registry, in $QMCRAD_BUILD_DIR/viewer/node_modules; viewer/package-lock.json
# pins it). A machine that has node and npm already (another distribution of them) keeps
# its own: Debian's npm conflicts with NodeSource's nodejs.
qmcrad_install_test_tools() {
  if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
    qmcrad_log "installing: nodejs npm"
    local sudo=()
    if [ "$(id -u)" -ne 0 ]; then sudo=(sudo); fi
    "${sudo[@]}" apt-get update -q
    DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -q --no-install-recommends nodejs npm
  fi
  local dir=$QMCRAD_BUILD_DIR/viewer
  mkdir -p "$dir"
  if ! cmp -s "$QMCRAD_ROOT/viewer/package-lock.json" "$dir/package-lock.json" || [ ! -d "$dir/node_modules" ]; then
    qmcrad_log "npm ci in $dir (viewer/package-lock.json)"
    cp "$QMCRAD_ROOT/viewer/package.json" "$QMCRAD_ROOT/viewer/package-lock.json" "$dir/"
    (cd "$dir" && npm ci --no-audit --no-fund --loglevel=error)
  fi
}

qmcrad_build() {
  local args=(-G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo)
  # CI builds with warnings as errors; QMCRAD_CMAKE_ARGS adds anything else (e.g. -DQMCRAD_SANITIZE=ON).
  if [ "${CI:-}" = "true" ]; then args+=(-DQMCRAD_WERROR=ON); fi
  # shellcheck disable=SC2206
  args+=(${QMCRAD_CMAKE_ARGS:-})
  qmcrad_log "configuring in $QMCRAD_BUILD_DIR"
  cmake -S "$QMCRAD_ROOT" -B "$QMCRAD_BUILD_DIR" "${args[@]}" >/dev/null
  qmcrad_log "building"
  cmake --build "$QMCRAD_BUILD_DIR" -j "$(nproc)"
}
