#!/usr/bin/env bash
# The room of issue #28 made in Blender (blender_room.py: a box, a point lamp, a spot and an
# area light, exported by the stock glTF exporter with Punctual Lights): qmcrad reads its
# lamp and spot (the area light is not in the file: a warning says Blender drops them), the
# check passes with warnings only, it solves with both lights in --json, and it renders,
# exposed (its mean display value and saturation).
#   check_blender_room.sh MESH PRE RENDER BLENDER|ROOM.glb OUT
# With a blender program the room is made now; with a .glb, it is that file (the fixture
# tests/scene/fixtures/gltf/blender/room.glb is what Blender 3.4.1 wrote from
# blender_room.py, so that the test runs where Blender is not installed).
set -euo pipefail
mesh=$1 pre=$2 render=$3 source=$4 out=$5
mkdir -p "$out"
case $source in
  *.glb) cp "$source" "$out/room.glb" ;;
  *) "$source" -b --factory-startup --python-exit-code 1 --python "$(dirname "$0")/blender_room.py" -- "$out/room.glb" >/dev/null 2>&1 ;;
esac
status=0
"$mesh" check "$out/room.glb" >"$out/check.txt" 2>&1 || [ $? -eq 1 ] || { echo "FAIL: qmcrad-mesh check refused the room"; cat "$out/check.txt"; status=1; }
grep -q "light sources *2" "$out/check.txt" || { echo "FAIL: not two light sources:"; cat "$out/check.txt"; status=1; }
grep -q "drops area lights" "$out/check.txt" || { echo "FAIL: no warning of the dropped area light"; status=1; }
"$pre" "$out/room.glb" -o "$out/room.sol" --paths 20000 --json >"$out/room.json" 2>"$out/room.err" || { echo "FAIL: the room does not solve"; cat "$out/room.err"; status=1; }
for k in '"kind": "point"' '"kind": "spot"' '"back_face_hits": 0,'; do
  grep -q "$k" "$out/room.json" || { echo "FAIL: --json lacks $k"; status=1; }
done
"$render" "$out/room.glb" "$out/room.sol" -o "$out/room.png" --width 64 --height 48 --json >"$out/render.json" 2>"$out/render.err" &&
  [ -s "$out/room.png" ] || { echo "FAIL: the room does not render"; cat "$out/render.err"; status=1; }
# Metered by default (#39): the exported 5435 cd lamp made every pixel white at radiance 1 =
# white; now the mean display value lies between 0.15 and 0.65 with at most 3% saturated
# (measured 0.46 and 0%; --exposure-absolute gives 1.0 and 100%).
mean=$(sed -n 's/.*"mean_display_value": \([0-9.e+-]*\).*/\1/p' "$out/render.json")
saturated=$(sed -n 's/.*"saturated_fraction": \([0-9.e+-]*\).*/\1/p' "$out/render.json")
awk -v m="$mean" -v s="$saturated" 'BEGIN { exit !(m >= 0.15 && m <= 0.65 && s <= 0.03) }' ||
  { echo "FAIL: the room's image is not exposed: mean display value '$mean', saturated fraction '$saturated'"; status=1; }
[ $status -eq 0 ] && echo "blender room: read, checked and solved with its point lamp and spot"
exit $status
