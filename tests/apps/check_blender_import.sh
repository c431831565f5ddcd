#!/usr/bin/env bash
# The exports show their radiance in Blender: a solution's .glb (COLOR_0, read by the
# material) and its PLY (per-vertex colours) imported with `blender -b`, each checked by
# blender_import.py.   check_blender_import.sh PRE BLENDER SCENES OUT
set -euo pipefail
pre=$1 blender=$2 scenes=$3 out=$4
mkdir -p "$out"
"$pre" "$scenes/cornell-box/scene.toml" -o "$out/box.qrs" --paths 100000 --threads 2 \
  --export-gltf "$out/box.glb" --export-ply "$out/box.ply" >/dev/null
status=0
for f in box.glb box.ply; do
  # At least 100 coloured values: the box's element mesh has about 400 vertices.
  "$blender" -b --factory-startup --python "$(dirname "$0")/blender_import.py" -- "$out/$f" 100 2>&1 \
    | grep -E "colour attribute|blender import|Error" || true
  "$blender" -b --factory-startup --python-exit-code 1 --python "$(dirname "$0")/blender_import.py" -- "$out/$f" 100 >/dev/null 2>&1 || status=1
done
exit $status
