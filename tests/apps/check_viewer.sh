#!/usr/bin/env bash
# The browser viewer shows what qmcrad-render shows: the Cornell box's solution exported as
# .glb, opened in headless Chromium from the scene's camera (viewer/screenshot.mjs), against
# qmcrad-render --quality high of the same solution and camera, both sRGB PNGs, both at
# the absolute exposure (radiance 1 is white: the transform is compared, not the meters).
#   check_viewer.sh PRE RENDER COMPARE NODE MODULES WWW SCENES OUT [SCENE [TOLERANCE]]
# SCENE (default SCENES/cornell-box/scene.toml) is rendered from its camera "main".
#
# The tolerance: RMSE of the display values (0..1) at most 0.035. The two differ where
# they should: the render's direct light is exact per pixel (sharp shadow edges) where
# the viewer interpolates the element mesh's values, and a rasteriser's edge pixels are
# not a ray tracer's. Measured 0.022; the same viewer at +0.5 EV gives 0.052. The textured
# floor (tests/scene/fixtures/textures/floor_lit.toml, at most 0.02): 0.0051, and 0.043 when
# the viewer showed each element's mean colour instead of the texture times the light.
set -euo pipefail
pre=$1 render=$2 compare=$3 node=$4 modules=$5 www=$6 scenes=$7 out=$8
scene=${9:-$scenes/cornell-box/scene.toml} tolerance=${10:-0.035}
mkdir -p "$out"
"$pre" "$scene" -o "$out/box.qrs" --paths 1000000 --threads 2 --export-gltf "$out/box.glb" >/dev/null
"$render" "$scene" "$out/box.qrs" -o "$out/render.png" --quality high --threads 2 --exposure-absolute >/dev/null
shot=$(cd "$modules/.." && "$node" "$(cd "$(dirname "$0")/../../viewer" && pwd)/screenshot.mjs" "$www" "$out/box.glb" "$out/viewer.png" 256 256 main radiance absolute=1)
echo "$shot"
# The values under the cursor: the element read from the binary arrays, with its lux.
echo "$shot" | grep -Eq "probe at the centre: element [0-9]+ \(triangle [0-9]+\).*cd/m².*illuminance [0-9.e+-]+ lx" \
  || { echo "FAIL: the page gives no element's values at the centre"; exit 1; }
# qmcrad-compare exits as idiff does (1: pixels over its threshold): the metric is what counts.
rmse=$("$compare" "$out/viewer.png" "$out/render.png" --metric rmse || true)
case $rmse in [0-9]*) ;; *) echo "FAIL: no RMSE from qmcrad-compare: $rmse"; exit 1 ;; esac
"$compare" "$out/viewer.png" "$out/render.png" -o "$out/difference.png" >/dev/null 2>&1 || true
# T-junctions (a finer element's corner on a coarser one's side): the image's step across
# them against that across ordinary edges (viewer.js, qmcradSeams), in display codes. The
# refined Cornell box measured 1.39 at 130 T-vertices against 0.68 at 2366 ordinary edges;
# the same solution exported by the old rule (unfix_t_junctions.py, checked below) 3.86.
seams_ok() {  # the screenshot's output: steps within 1.5 codes of the ordinary edges'
  echo "$1" | python3 -c '
import json, sys
for line in sys.stdin:
    if line.startswith("seams: "):
        s = json.loads(line[7:])
        ok = s["t_junctions"] == 0 or s["t_median"] <= s["ordinary_median"] + 1.5
        print(("" if ok else "over ") + "T-junction step %s codes at %d, ordinary %s at %d" %
              (s["t_median"], s["t_junctions"], s["ordinary_median"], s["ordinary"]))
        sys.exit(0 if ok else 1)
sys.exit(2)'
}
seams_ok "$shot" || { echo "FAIL: the viewer shows bands along the element mesh's T-junctions"; exit 1; }
if [ -z "${9:-}" ]; then
  python3 "$(dirname "$0")/unfix_t_junctions.py" "$out/box.glb" "$out/unfixed.glb" > /dev/null
  unfixed=$(cd "$modules/.." && "$node" "$(cd "$(dirname "$0")/../../viewer" && pwd)/screenshot.mjs" "$www" "$out/unfixed.glb" "$out/unfixed.png" 256 256 main radiance absolute=1)
  ! seams_ok "$unfixed" > /dev/null || { echo "FAIL: the T-junction measure does not see the old export's bands"; exit 1; }
  echo "the old rule's export: $(seams_ok "$unfixed" || true)"
fi
echo "viewer against qmcrad-render: RMSE $rmse (at most $tolerance); difference image $out/difference.png"
awk -v r="$rmse" -v t="$tolerance" 'BEGIN { exit !(r <= t) }' || { echo "FAIL: the viewer's image is not qmcrad-render's"; exit 1; }
