#!/usr/bin/env bash
# The browser viewer on a large model: the over-tessellated nave (scripts/make_nave.py,
# 75 488 triangles) solved at 10^6 paths and exported as .glb, opened in headless Chromium
# (viewer/screenshot.mjs) with and without clusters. The screenshot and its probes complete
# (the seam probe cast a ray per edge: hours on this model, and the page was closed first);
# with clusters no triangle is black in the export and the image is continuous across the
# triangles' edges.
#   check_viewer_large.sh PRE NODE MODULES WWW OUT
#
# The tolerance: the median step across ordinary edges, in display codes (0..255), at most
# 7. Measured at 240 x 160: 4.5 with clusters and 11 without (the columns' facets black or
# speckled); the step halves again at 480 x 320 (2 against 9).
set -euo pipefail
pre=$1 node=$2 modules=$3 www=$4 out=$5
mkdir -p "$out"
python3 "$(dirname "$0")/../../scripts/make_nave.py" "$out" >/dev/null
shot() {  # shot NAME PRE-OPTIONS...: the median step across ordinary edges
  local name=$1
  shift
  "$pre" "$out/scene.toml" -o "$out/$name.qrs" --paths 1000000 --threads 2 --export-gltf "$out/$name.glb" \
    --export-csv "$out/$name.csv" "$@" >/dev/null 2>&1
  local s
  s=$(cd "$modules/.." && "$node" "$(cd "$(dirname "$0")/../../viewer" && pwd)/screenshot.mjs" "$www" "$out/$name.glb" \
    "$out/$name.png" 240 160 main radiance absolute=1)
  echo "$s" >&2
  echo "$s" | grep -q "^screenshot: $out/$name.png" || { echo "FAIL: no screenshot of the $name nave"; exit 1; }
  echo "$s" | sed -n 's/^seams: .*"ordinary_median":\([0-9.e+-]*\).*/\1/p'
}
clustered=$(shot clustered)
alone=$(shot alone --cluster off)
black=$(awk -F, 'NR > 1 && $9 == 0' "$out/clustered.csv" | wc -l)
echo "ordinary edges' median step: $clustered with clusters, $alone without; triangles without light: $black"
[ "$black" -eq 0 ] || { echo "FAIL: $black triangles without light in the clustered export"; exit 1; }
python3 -c "import sys; sys.exit(0 if float('$clustered') <= 7 < float('$alone') else 1)" \
  || { echo "FAIL: the median step across edges is $clustered with clusters (at most 7) and $alone without (above 7)"; exit 1; }
