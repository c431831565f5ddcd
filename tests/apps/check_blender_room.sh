#!/usr/bin/env bash
# The room of issue #28 made in Blender (blender_room.py: a box, a point lamp, a spot and an
# area light, exported by the stock glTF exporter with Punctual Lights): qmcrad reads its
# lamp and spot (the area light is not in the file: a warning says Blender drops them), the
# check passes with warnings only, and it solves with both lights in --json.
#   check_blender_room.sh MESH PRE BLENDER OUT
set -euo pipefail
mesh=$1 pre=$2 blender=$3 out=$4
mkdir -p "$out"
"$blender" -b --factory-startup --python-exit-code 1 --python "$(dirname "$0")/blender_room.py" -- "$out/room.glb" >/dev/null 2>&1
status=0
"$mesh" check "$out/room.glb" >"$out/check.txt" 2>&1 || [ $? -eq 1 ] || { echo "FAIL: qmcrad-mesh check refused the room"; cat "$out/check.txt"; status=1; }
grep -q "light sources *2" "$out/check.txt" || { echo "FAIL: not two light sources:"; cat "$out/check.txt"; status=1; }
grep -q "drops area lights" "$out/check.txt" || { echo "FAIL: no warning of the dropped area light"; status=1; }
"$pre" "$out/room.glb" -o "$out/room.sol" --paths 20000 --json >"$out/room.json" 2>"$out/room.err" || { echo "FAIL: the room does not solve"; cat "$out/room.err"; status=1; }
for k in '"kind": "point"' '"kind": "spot"' '"back_face_hits": 0,'; do
  grep -q "$k" "$out/room.json" || { echo "FAIL: --json lacks $k"; status=1; }
done
[ $status -eq 0 ] && echo "blender room: read, checked and solved with its point lamp and spot"
exit $status
