#!/usr/bin/env python3
"""A glTF copy of an OBJ scene solves to the OBJ's per-triangle answer.

  check_gltf_copy.py PREPROCESS ROOT OUT [MESH]

The copies are written by scripts/obj_to_gltf.py (the standard library only, not qmcrad's
writer): the cube's coordinates are exact in float, so its copies (a .glb under two node
matrices with non-indexed lights, and a plain .gltf) must give the same bytes of CSV, the
element refinement included. The Cornell box's are not (0.278 is no float): its copy moves
vertices by up to 3e-8 m, which moves the hits of the paths that graze an edge; the rest
of the answer is the same, so each triangle's radiance agrees to 1e-3 of the mean (the
box's radiance has a 95% half-width near 1e-2 of the mean at these paths: the bound
catches a wrong material, emission or sidedness, not the rounding). With MESH
(qmcrad-mesh, to list triangles), Blender's own export of the box as well
(tests/scene/fixtures/gltf/blender), matched triangle by triangle.
"""

import csv
import math
import os
import subprocess
import sys

pre, root, out = sys.argv[1:4]
os.makedirs(out, exist_ok=True)
conv = os.path.join(root, "scripts", "obj_to_gltf.py")
failures = []


def run(args):
    r = subprocess.run(args, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"FAIL: {' '.join(args)} exited {r.returncode}:\n{r.stderr}")
    return r


def solve(scene, name, extra):
    csv_path = os.path.join(out, name + ".csv")
    run([pre, scene, "-o", os.path.join(out, name + ".qrs"), "--export-csv", csv_path, "--threads", "2"] + extra)
    with open(csv_path, newline="") as f:
        return list(csv.DictReader(f))


# The cube: bitwise.
cube = os.path.join(root, "data", "scenes", "cube", "scene.toml")
run([sys.executable, conv, cube, os.path.join(out, "cube.glb"), "--transform", "--strip-lights"])
run([sys.executable, conv, cube, os.path.join(out, "cube.gltf")])
args = ["--paths", "50000"]
solve(cube, "cube-obj", args)
want = open(os.path.join(out, "cube-obj.csv")).read()
for copy in ("cube.glb", "cube.gltf"):
    solve(os.path.join(out, copy), "cube-" + copy.replace(".", "-"), args)
    got = open(os.path.join(out, "cube-" + copy.replace(".", "-") + ".csv")).read()
    if got != want:
        failures.append(f"{copy}: its CSV differs from the OBJ's")
    else:
        print(f"ok: {copy} gives the OBJ's CSV, byte for byte ({len(want.splitlines()) - 1} elements)")

# The Cornell box, per triangle.
box = os.path.join(root, "data", "scenes", "cornell-box", "scene.toml")
run([sys.executable, conv, box, os.path.join(out, "cornell-box.glb"), "--transform", "--strip-lights"])
args = ["--paths", "100000", "--refine", "none"]
a = solve(box, "box-obj", args)
b = solve(os.path.join(out, "cornell-box.glb"), "box-glb", args)
if len(a) != len(b):
    failures.append(f"cornell-box.glb: {len(b)} triangles, the OBJ {len(a)}")
else:
    def radiance(row):
        return [float(row["emitted_" + c]) + float(row["reflected_" + c]) for c in "rgb"]
    mean = sum(sum(radiance(r)) for r in a) / (3 * len(a))
    worst = max(abs(x - y) for ra, rb in zip(a, b) for x, y in zip(radiance(ra), radiance(rb)))
    if worst > 1e-3 * mean:
        failures.append(f"cornell-box.glb: a triangle's radiance differs by {worst:.3g} (mean {mean:.3g})")
    else:
        print(f"ok: cornell-box.glb: every triangle within {worst:.3g} of the OBJ's (mean radiance {mean:.3g})")

# Blender's own export of the box (tests/scene/fixtures/gltf/blender), one-sided again:
# the same triangles in another order (by material), so they are matched by centroid.
blender = os.path.join(root, "tests", "scene", "fixtures", "gltf", "blender", "one-sided.toml")
mesh = sys.argv[4] if len(sys.argv) > 4 else None
if mesh:
    c = solve(blender, "box-blender", args)
    def centroids(scene, rows):
        # qmcrad-mesh clean writes the triangles as OBJ: their centroids, in order.
        obj = os.path.join(out, os.path.basename(os.path.dirname(scene)) + "-tri.obj")
        r = subprocess.run([mesh, "clean", scene, obj, "--weld-tolerance", "1e-12"], capture_output=True, text=True)
        vs, cs = [], []
        for line in open(obj):
            t = line.split()
            if t and t[0] == "v":
                vs.append([float(x) for x in t[1:4]])
            elif t and t[0] == "f":
                p = [vs[int(x.split("/")[0]) - 1] for x in t[1:4]]
                cs.append(tuple(round(sum(q[k] for q in p) / 3, 4) for k in range(3)))
        return cs
    ca, cc = centroids(box, a), centroids(blender, c)
    if len(ca) != len(a) or len(cc) != len(c):
        failures.append("blender: clean changed the triangle count")
    else:
        by = {k: i for i, k in enumerate(cc)}
        unmatched = [k for k in ca if k not in by]
        if unmatched:
            failures.append(f"blender: {len(unmatched)} OBJ triangles have no counterpart, e.g. {unmatched[0]}")
        else:
            # Another triangle order gives the light's triangles other points of the
            # sequence: the two answers differ by their noise, not bitwise. Area-weighted,
            # the RMS difference of the two 10^5-path answers is 1.1e-3 of the mean (noise);
            # the bound is nine times that (a lamp 10% too bright moves it by 1e-1).
            area = [float(r["area"]) for r in a]
            sq = sum(area[i] * sum((x - y) ** 2 for x, y in zip(radiance(a[i]), radiance(c[by[k]]))) / 3 for i, k in enumerate(ca))
            rms = math.sqrt(sq / sum(area))
            if rms > 1e-2 * mean:
                failures.append(f"blender: the RMS difference per triangle is {rms:.3g} (mean {mean:.3g})")
            else:
                print(f"ok: Blender's export: RMS difference per triangle {rms:.3g} against the OBJ's (mean radiance {mean:.3g})")

for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
