#!/usr/bin/env bash
# The browser viewer meters as qmcrad-render does (#39): Blender's room (its 100 W lamp
# exported as 5435 cd), opened at the default settings, shows a mean display value between
# 0.15 and 0.65 with at most 3% of its pixels saturated; with absolute=1 (radiance 1 is
# white, the viewer's old rule) it is white. And the meter agrees with qmcrad-render's on the
# same view within 0.25 EV: the viewer interpolates the elements' radiance where the render
# computes each pixel's direct light, so their log-averages differ a little.
#   check_viewer_exposure.sh PRE RENDER NODE MODULES WWW ROOM.glb OUT
set -euo pipefail
pre=$1 render=$2 node=$3 modules=$4 www=$5 room=$6 out=$7
mkdir -p "$out"
"$pre" "$room" -o "$out/room.qrs" --paths 200000 --threads 2 --export-gltf "$out/room_solution.glb" >/dev/null 2>&1
shot() {  # shot NAME [KEY=VALUE]: the page's "shown" JSON
  local s
  s=$(cd "$modules/.." && "$node" "$(cd "$(dirname "$0")/../../viewer" && pwd)/screenshot.mjs" "$www" \
    "$out/room_solution.glb" "$out/$1.png" 160 120 "" radiance "${@:2}")
  echo "$s" | grep -q "^screenshot: $out/$1.png" || { echo "FAIL: no screenshot ($1): $s"; exit 1; }
  echo "$s" | sed -n 's/^shown: //p'
}
metered=$(shot metered)
absolute=$(shot absolute absolute=1)
"$render" "$room" "$out/room.qrs" -o "$out/render.png" --width 160 --height 120 --json >"$out/render.json" 2>/dev/null
echo "viewer metered: $metered; absolute: $absolute"
python3 - "$metered" "$absolute" "$out/render.json" <<'PY' || { echo "FAIL: the viewer's exposure of the room"; exit 1; }
import json, sys
m, a = json.loads(sys.argv[1]), json.loads(sys.argv[2])
r = json.load(open(sys.argv[3]))["exposure"]
print(f"render: {r['ev']:.2f} EV, mean display value {r['mean_display_value']:.3f}; viewer: {m['ev']:.2f} EV, {m['mean_display_value']:.3f}")
ok = 0.15 <= m["mean_display_value"] <= 0.65 and m["saturated_fraction"] <= 0.03
ok = ok and a["mean_display_value"] > 0.95 and abs(m["ev"] - r["ev"]) <= 0.25
sys.exit(0 if ok else 1)
PY
