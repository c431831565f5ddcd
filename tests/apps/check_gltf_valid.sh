#!/usr/bin/env bash
# Every data scene's exports pass the Khronos glTF validator with no error: the solution
# (qmcrad-preprocess --export-gltf, refined element mesh) and the scene (qmcrad-mesh
# clean OUT.glb).  check_gltf_valid.sh PRE MESH NODE MODULES_DIR SCENES OUT
set -euo pipefail
pre=$1 mesh=$2 node=$3 modules=$4 scenes=$5 out=$6
mkdir -p "$out"
files=()
for dir in "$scenes"/*/; do
  name=$(basename "$dir")
  "$pre" "$dir/scene.toml" -o "$out/$name.qrs" --paths 20000 --threads 2 --export-gltf "$out/$name.glb" >/dev/null 2>&1 \
    || { echo "FAIL: qmcrad-preprocess $name"; exit 1; }
  # clean exits 1 when it had something to repair (warnings): the file is written either way.
  "$mesh" clean "$dir/scene.toml" "$out/$name-scene.glb" >/dev/null 2>&1 || [ $? -eq 1 ] || { echo "FAIL: qmcrad-mesh clean $name"; exit 1; }
  files+=("$out/$name.glb" "$out/$name-scene.glb")
done
cd "$modules/.."
"$node" "$(dirname "$0")/../../viewer/validate.mjs" "${files[@]}"
