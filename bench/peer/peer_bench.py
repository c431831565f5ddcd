#!/usr/bin/env python3
"""qmcrad against Blender's Cycles: time to a set of image errors, in one run.

    bench/peer/peer_bench.py [--build build] [--scenes furnace,cornell-box,office,living-room]
                             [--references DIR] [--out DIR] [--threads 2]
                             [--cycles-spp 16,64,256,1024] [--levels 0.1,0.05,0.03,0.02,0.01]
                             [--qmcrad "NAME:PREPROCESS OPTIONS|RENDER OPTIONS" ...]

For each scene, both tools render the scene's first camera at its size and are scored
against the same converged reference:
  - furnace: data/scenes/cube with every material rho = 1/2, L0 = 1/2 (qmcrad-preprocess
    --analytic; the Cycles script's --analytic 0.5,0.5); the exact image is 1 everywhere;
  - the others: REFERENCES/SCENE/reference.exr, made by scripts/make_reference.sh (two
    halves of a fine uniform mesh, adaptive eye rays; its own error is in reference.json).
Cycles renders the scene as qmcrad models it (bench/peer/cycles_render.py: the mesh that
qmcrad-mesh clean writes in world coordinates, Lambertian materials, one-sided faces, box
filter of 1 px, 30 bounces, no clamping or denoising) with a fixed thread count, at each
of --cycles-spp samples per pixel; its seconds are those of bpy.ops.render.render (scene
sync, BVH and render; Blender's start-up is not counted). qmcrad runs each --qmcrad setting
(qmcrad-preprocess, then qmcrad-render; default: the three quality levels and a point
beyond); its seconds are both processes' wall time, loading included.

The error is the relative RMSE, sqrt(sum (a - r)^2 / sum r^2) over the pixels and
channels, with the pixels where the reference exceeds 1 in a channel (the lights and the
parts of their edges brighter than any wall) left out (qmcrad-compare --metric
relative_rmse --exclude-above 1); in the furnace (every pixel 1) nothing is left out. The
all-pixels figure is reported beside it. Time to an error level is read off each tool's
curve, log-log between the two settings that bracket it; ratio = Cycles' time over
qmcrad's. Levels below twice the reference's own error are not reported.

Prints a Markdown table; writes OUT/peer.csv and OUT/peer.md. Without blender on the PATH,
the Cycles half is skipped with a message and qmcrad's curve is still measured.
"""

import argparse
import json
import math
import os
import shutil
import subprocess
import sys
import time
import tomllib

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))

DEFAULT_QMCRAD = [
    "low:--quality low|--quality low",
    "medium:--quality medium|--quality medium",
    "high:--quality high|--quality high",
    "beyond:--quality high --paths 2000000|--quality high --pixel-error 0.015 --max-spp 2048",
]


def run(cmd, ok=(0,)):
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode not in ok:
        sys.exit(f"peer_bench: {' '.join(cmd)}: exit {r.returncode}\n{r.stderr}")
    return r.stdout


def score(cmp, image, reference, furnace):
    masked = ["--exclude-above", "1"] if not furnace else []
    # qmcrad-compare exits as idiff does (1 warning, 2 failure at its thresholds): the metric is printed either way.
    e = float(run([cmp, image, reference, "--metric", "relative_rmse"] + masked, ok=(0, 1, 2)).strip())
    e_all = float(run([cmp, image, reference, "--metric", "relative_rmse"], ok=(0, 1, 2)).strip())
    return e, e_all


def time_to(points, level):
    """Seconds to reach level on a curve of (seconds, error): log-log between the bracketing
    settings; None when no setting reaches it; the cheapest time when every one does."""
    pts = sorted(points)
    if not pts or min(e for _, e in pts) > level:
        return None, "not reached"
    if pts[0][1] <= level:
        return pts[0][0], "<="
    for (t0, e0), (t1, e1) in zip(pts, pts[1:]):
        if e0 > level >= e1:
            f = (math.log(e0) - math.log(level)) / (math.log(e0) - math.log(e1))
            return math.exp(math.log(t0) + f * (math.log(t1) - math.log(t0))), ""
    # Errors that do not fall monotonically: the first setting that reaches the level.
    for t, e in pts:
        if e <= level:
            return t, ""
    return None, "not reached"


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--build", default=os.path.join(ROOT, "build"))
    p.add_argument("--scenes", default="furnace,cornell-box,office,living-room")
    p.add_argument("--references", default=os.path.join(ROOT, "docs", "results", "peer", "references"))
    p.add_argument("--out", default="peer-bench")
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--cycles-spp", default="16,64,256,1024")
    p.add_argument("--levels", default="0.1,0.05,0.03,0.02,0.01,0.005")
    p.add_argument("--qmcrad", action="append", help="NAME:PREPROCESS OPTIONS|RENDER OPTIONS (repeatable)")
    a = p.parse_args()
    apps = os.path.join(a.build, "apps")
    pre = os.path.join(apps, "qmcrad-preprocess", "qmcrad-preprocess")
    ren = os.path.join(apps, "qmcrad-render", "qmcrad-render")
    cmp = os.path.join(apps, "qmcrad-compare", "qmcrad-compare")
    mesh = os.path.join(apps, "qmcrad-mesh", "qmcrad-mesh")
    for tool in (pre, ren, cmp, mesh):
        if not os.access(tool, os.X_OK):
            sys.exit(f"peer_bench: {tool} not built (cmake --build {a.build})")
    blender = shutil.which("blender")
    if not blender:
        print("peer_bench: blender is not installed (apt-get install blender): Cycles is skipped", file=sys.stderr)
    os.makedirs(a.out, exist_ok=True)
    levels = [float(v) for v in a.levels.split(",")]
    settings = []
    for spec in a.qmcrad or DEFAULT_QMCRAD:
        name, rest = spec.split(":", 1)
        pre_opts, ren_opts = rest.split("|", 1)
        settings.append((name, pre_opts.split(), ren_opts.split()))

    rows, csv = [], ["scene,tool,setting,seconds,relative_rmse,relative_rmse_all_pixels"]
    for scene_name in a.scenes.split(","):
        furnace = scene_name == "furnace"
        data = os.path.join(ROOT, "data", "scenes", "cube" if furnace else scene_name)
        scene_file = os.path.join(data, "scene.toml")
        with open(scene_file, "rb") as f:
            cam = tomllib.load(f)["cameras"][0]
        width, height = cam["width"], cam["height"]
        work = os.path.join(a.out, scene_name)
        os.makedirs(work, exist_ok=True)
        if furnace:
            reference, own = os.path.join(work, "exact.exr"), 0.0
            run(["oiiotool", "--pattern", "constant:color=1,1,1", f"{width}x{height}", "3", "-d", "float", "-o", reference])
        else:
            reference = os.path.join(a.references, scene_name, "reference.exr")
            if not os.path.exists(reference):
                sys.exit(f"peer_bench: no reference {reference} (scripts/make_reference.sh; docs/RESULTS.md says how)")
            with open(os.path.join(a.references, scene_name, "reference.json")) as f:
                own = json.load(f)["halves_relative_rmse"] / 2
        curves = {"qmcrad": [], "cycles": []}

        for name, pre_opts, ren_opts in settings:
            sol, img = os.path.join(work, f"{name}.qsol"), os.path.join(work, f"qmcrad-{name}.exr")
            t0 = time.perf_counter()
            run([pre, scene_file, "-o", sol, "--threads", str(a.threads)] + (["--analytic"] if furnace else []) + pre_opts)
            t1 = time.perf_counter()
            run([ren, scene_file, sol, "-o", img, "--threads", str(a.threads)] + ren_opts)
            seconds = time.perf_counter() - t0
            e, e_all = score(cmp, img, reference, furnace)
            curves["qmcrad"].append((seconds, e))
            csv.append(f"{scene_name},qmcrad,{name},{seconds:.3f},{e:.5g},{e_all:.5g}")
            print(f"  {scene_name} qmcrad {name}: {seconds:.2f} s (preprocess {t1 - t0:.2f} s), error {e:.4g} "
                  f"(all pixels {e_all:.4g})", file=sys.stderr)

        if blender:
            obj = os.path.join(work, "scene.obj")
            run([mesh, "clean", scene_file, obj], ok=(0, 1))  # 1: warnings (the open Cornell box)
            vec = lambda v: ",".join(repr(float(x)) for x in v)
            for spp in [int(v) for v in a.cycles_spp.split(",")]:
                img, timing = os.path.join(work, f"cycles-{spp}.exr"), os.path.join(work, f"cycles-{spp}.json")
                cmd = [blender, "-b", "--factory-startup", "-noaudio", "--python", os.path.join(HERE, "cycles_render.py"), "--",
                       "--obj", obj, "--eye", vec(cam["eye"]), "--look-at", vec(cam["look_at"]),
                       "--up", vec(cam.get("up", [0, 1, 0])), "--fov-y", str(cam.get("fov_y", 60.0)),
                       "--width", str(width), "--height", str(height), "--spp", str(spp), "--threads", str(a.threads),
                       "--out", img, "--timing", timing] + (["--analytic", "0.5,0.5"] if furnace else [])
                run(cmd)
                with open(timing) as f:
                    seconds = json.load(f)["seconds"]
                e, e_all = score(cmp, img, reference, furnace)
                curves["cycles"].append((seconds, e))
                csv.append(f"{scene_name},cycles,{spp} spp,{seconds:.3f},{e:.5g},{e_all:.5g}")
                print(f"  {scene_name} cycles {spp} spp: {seconds:.2f} s, error {e:.4g} (all pixels {e_all:.4g})",
                      file=sys.stderr)

        for level in levels:
            if level < 2 * own:
                continue
            tq, nq = time_to(curves["qmcrad"], level)
            tc, nc = time_to(curves["cycles"], level) if blender else (None, "skipped")
            ratio = f"{tc / tq:.1f}" if tq and tc and not nq and not nc else ""
            fmt = lambda t, note: (f"{note} {t:.2f}".strip() if t else note)
            rows.append(f"| {scene_name} | {level:g} | {fmt(tq, nq)} | {fmt(tc, nc)} | {ratio} |")

    table = ["| scene | relative RMSE | qmcrad seconds | Cycles seconds | Cycles / qmcrad |", "|---|---:|---:|---:|---:|"] + rows
    with open(os.path.join(a.out, "peer.csv"), "w") as f:
        f.write("\n".join(csv) + "\n")
    with open(os.path.join(a.out, "peer.md"), "w") as f:
        f.write("\n".join(table) + "\n")
    print("\n".join(table))


main()
