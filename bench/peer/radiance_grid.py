#!/usr/bin/env python3
"""qmcrad against Radiance on a work plane lit by IES luminaires, in one run.

    bench/peer/radiance_grid.py --radiance BIN [--build build] [--scene data/scenes/office-downlights/scene.toml]
                                [--grid NAME] [--out out/radiance-grid] [--threads 2] [--levels 0.01,0.005,0.002]
                                [--replicates 8] [--radiance-luminaire point|ies] [--qmcrad-ladder ...]
                                [--radiance-ladder ...]

Radiance is what lighting people trust. It is not a Debian package: build it from NREL's
source (bench/peer/build_radiance.sh SRC: CMake, headless, rtrace, oconv, ies2rad), and give
its bin/ as BIN (its lib/ beside it holds source.cal).

The scene goes to Radiance as qmcrad models it: every triangle a polygon of a `plastic` of
the triangle's reflectance (no specular: Lambertian), each photometric light through
ies2rad (metres, white) turned from Radiance's z-up nadir to the light's direction, no
emissive surface (the script refuses a scene that has one: Radiance's `light` material
does not reflect, qmcrad's emitters do). A qmcrad photometric light is a point with no
body, so by default its Radiance twin is ies2rad's illum sphere of 5 mm (-i): it gives the
direct light and lets indirect rays through. --radiance-luminaire ies uses the file's
luminous opening instead (here a 0.15 m square 2 cm under the ceiling), a `light` polygon
that absorbs what reaches it and shadows the ceiling: the grid is then 0.09 % darker
(measured: 243.84 against 244.06 lx, -ad 4096). Both tools read the grid's points (from a
quick qmcrad-render --grids); qmcrad by --points (numbers only, as rtrace gives), Radiance
by `rtrace -I` with -aa 0 (no irradiance cache: a pure Monte Carlo estimate, converging as
qmcrad's does), -ab 16 and -lw 1e-7: with -ab 8 the room's light past the eighth bounce is
left out and Radiance's grid is 0.3% low (243.15 lx at -ab 8, 243.91 at -ab 16).

For each tool: a ladder of settings, each timed (wall clock, all processes, loading
included, --threads threads: qmcrad's threads, rtrace -n). The last rung is run
--replicates times with other seeds (qmcrad --seed; rtrace -u+, seeded by the clock):
their mean is the tool's converged grid, their spread its noise. Printed:
  - agreement: per point Welch's t of the two converged grids (the difference over the
    standard error of the difference of two replicate means), its RMS against the RMS
    expected when the tools agree (above 1 for few replicates: a t of v degrees of freedom
    has E t^2 = v / (v - 2)), its maximum, and the grids' means with the standard error
    of their difference;
  - time to each level: each rung's RMS relative error against the tool's own converged
    grid, the time to the level read off log-log between the rungs that bracket it, and
    Radiance's time over qmcrad's.
Lux from both tools' RGB irradiance with the same weights (Rec.709 Y, 179 lm/W), so that
colour does not enter the comparison. Writes OUT/radiance-grid.md and .csv.
"""

import argparse
import csv
import math
import os
import re
import shutil
import subprocess
import sys
import time
import tomllib

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
Y = (0.2126, 0.7152, 0.0722)
EFFICACY = 179.0


def run(cmd, cwd=None, stdin=None, env=None):
    r = subprocess.run(cmd, cwd=cwd, input=stdin, capture_output=True, text=True, env=env)
    if r.returncode != 0:
        sys.exit(f"radiance_grid: {' '.join(cmd)}: exit {r.returncode}\n{r.stderr}")
    return r.stdout


def read_mtl(path):
    kd, name = {}, None
    for line in open(path):
        t = line.split()
        if not t:
            continue
        if t[0] == "newmtl":
            name = " ".join(t[1:])
            kd[name] = (0.5, 0.5, 0.5)
        elif t[0] == "Kd" and name is not None:
            kd[name] = tuple(float(v) for v in t[1:4])
        elif t[0] == "Ke" and name is not None and any(float(v) > 0 for v in t[1:4]):
            kd.setdefault("__emits__", set()).add(name)
    return kd


def scene_to_radiance(scene_path, out):
    """office.rad (materials and polygons) and the lights' ies2rad files; returns the
    scene file's [[lights]] with ies and the names of the emissive materials left."""
    scene = tomllib.load(open(scene_path, "rb"))
    base = os.path.dirname(os.path.abspath(scene_path))
    overrides = scene.get("materials", {})
    polys = []
    mats = {}
    emits = set()
    for mesh in scene.get("meshes", []):
        obj = os.path.join(base, mesh["file"])
        verts, mat = [], mesh.get("material", "default")
        kd = {}
        for line in open(obj):
            t = line.split()
            if not t:
                continue
            if t[0] == "mtllib":
                kd.update(read_mtl(os.path.join(os.path.dirname(obj), " ".join(t[1:]))))
            elif t[0] == "v":
                verts.append(tuple(float(v) for v in t[1:4]))
            elif t[0] == "usemtl":
                mat = " ".join(t[1:])
            elif t[0] == "f":
                idx = [int(p.split("/")[0]) for p in t[1:]]
                polys.append((mat, [verts[i - 1 if i > 0 else len(verts) + i] for i in idx]))
        for name in set(m for m, _ in polys):
            if name in overrides:
                r = overrides[name].get("reflectance", 0.5)
                mats[name] = tuple(r) if isinstance(r, list) else (r, r, r)
                if "emission" in overrides[name] or "lumens" in overrides[name] or "luminance" in overrides[name]:
                    emits.add(name)
            else:
                mats[name] = kd.get(name, (0.5, 0.5, 0.5))
                if name in kd.get("__emits__", set()):
                    emits.add(name)
    ident = lambda n: re.sub(r"[^A-Za-z0-9_]", "_", n)
    with open(os.path.join(out, "scene.rad"), "w") as f:
        for name, rho in sorted(mats.items()):
            f.write(f"void plastic m_{ident(name)}\n0\n0\n5 {rho[0]} {rho[1]} {rho[2]} 0 0\n\n")
        for k, (name, pts) in enumerate(polys):
            f.write(f"m_{ident(name)} polygon p{k}\n0\n0\n{3 * len(pts)}\n")
            for p in pts:
                f.write(f"\t{p[0]!r} {p[1]!r} {p[2]!r}\n")
    return scene, emits


def radiance_lights(scene, scene_path, out, bin_dir, luminaire):
    """Each [[lights]] with ies as an ies2rad luminaire (metres, white) placed by xform:
    Radiance's luminaire has its nadir along -z, C = 0 along +x and C = 90 along +y; the
    rotation R = Rz Ry Rx (xform -rx -ry -rz, in that order) takes them to the light's
    direction, c0 and cross(-direction, c0), as qmcrad orients a photometric table."""
    base = os.path.dirname(os.path.abspath(scene_path))
    done, lines = {}, []
    for k, light in enumerate(scene.get("lights", [])):
        if "ies" not in light:
            sys.exit("radiance_grid: only photometric (ies) lights are compared; light %d is not one" % k)
        src = os.path.join(base, light["ies"])
        if src not in done:
            stem = f"lum{len(done)}"
            shutil.copy(src, os.path.join(out, stem + ".ies"))
            body = ["-i", "0.005"] if luminaire == "point" else []
            run([os.path.join(bin_dir, "ies2rad"), "-dm", "-c", "1", "1", "1"] + body + ["-o", stem, stem + ".ies"], cwd=out)
            done[src] = stem
        unit = lambda v: [c / math.sqrt(sum(x * x for x in v)) for c in v]
        d = unit(light["direction"])
        c0 = light.get("c0", [0, 0, 1] if abs(d[0]) > 0.99 else [1, 0, 0])
        dot = sum(a * b for a, b in zip(c0, d))
        x = unit([a - dot * b for a, b in zip(c0, d)])
        y = [-(d[1] * x[2] - d[2] * x[1]), -(d[2] * x[0] - d[0] * x[2]), -(d[0] * x[1] - d[1] * x[0])]
        z = [-c for c in d]
        R = [[x[i], y[i], z[i]] for i in range(3)]  # columns: the images of +x, +y, +z
        beta = -math.asin(max(-1.0, min(1.0, R[2][0])))
        alpha = math.atan2(R[2][1], R[2][2])
        gamma = math.atan2(R[1][0], R[0][0])
        p = light["position"]
        lines.append("!xform -rx %r -ry %r -rz %r -t %r %r %r %s.rad" % (math.degrees(alpha), math.degrees(beta),
                                                                         math.degrees(gamma), p[0], p[1], p[2], done[src]))
    with open(os.path.join(out, "lights.rad"), "w") as f:
        f.write("\n".join(lines) + "\n")
    return len(lines)


def grid_points(build, scene, grid, out, threads):
    """qmcrad's grid points (from a quick --grids run): [(x, y, z, nx, ny, nz)]."""
    pre = os.path.join(build, "apps/qmcrad-preprocess/qmcrad-preprocess")
    ren = os.path.join(build, "apps/qmcrad-render/qmcrad-render")
    run([pre, scene, "-o", os.path.join(out, "probe.sol"), "--paths", "1000", "--threads", str(threads)])
    run([ren, scene, os.path.join(out, "probe.sol"), "--grids", os.path.join(out, "probe"), "--spp", "1", "--gather", "0"])
    name = re.sub(r"[^A-Za-z0-9_-]", "-", grid)
    rows = list(csv.DictReader(open(os.path.join(out, "probe", name + ".csv"))))
    return [tuple(float(r[k]) for k in ("x", "y", "z", "nx", "ny", "nz")) for r in rows]


def qmcrad_grid(build, scene, points_csv, out, threads, paths, spp, gather, seed, refine=None):
    """Illuminance at the grid's points (--points: numbers only, as rtrace -I gives; --grids
    would add the plan image and the table) and the seconds of both processes."""
    pre = os.path.join(build, "apps/qmcrad-preprocess/qmcrad-preprocess")
    ren = os.path.join(build, "apps/qmcrad-render/qmcrad-render")
    sol = os.path.join(out, "q.sol")
    t0 = time.perf_counter()
    run([pre, scene, "-o", sol, "--paths", str(paths), "--threads", str(threads), "--sequence", "sobol-owen", "--seed", str(seed)] +
        (["--refine", refine] if refine else []))
    lux_csv = os.path.join(out, "q.csv")
    run([ren, scene, sol, "--points", points_csv, "-o", lux_csv, "--spp", str(spp), "--gather", str(gather), "--threads",
         str(threads), "--seed", str(seed)])
    seconds = time.perf_counter() - t0
    lux = [float(r["illuminance_lux"]) for r in csv.DictReader(open(lux_csv))]
    return lux, seconds


def radiance_grid(bin_dir, out, points, threads, ad, ab=16):
    env = dict(os.environ, RAYPATH=".:" + os.path.join(os.path.dirname(bin_dir), "lib"),
               PATH=bin_dir + os.pathsep + os.environ.get("PATH", ""))  # oconv runs xform
    t0 = time.perf_counter()
    with open(os.path.join(out, "scene.oct"), "wb") as f:  # an octree is binary
        r = subprocess.run([os.path.join(bin_dir, "oconv"), "scene.rad", "lights.rad"], cwd=out, env=env, stdout=f,
                           stderr=subprocess.PIPE, text=False)
    if r.returncode != 0:
        sys.exit("radiance_grid: oconv: exit %d\n%s" % (r.returncode, r.stderr.decode(errors="replace")))
    stdin = "".join("%r %r %r %r %r %r\n" % p for p in points)
    res = run([os.path.join(bin_dir, "rtrace"), "-h", "-I", "-u+", "-n", str(threads), "-aa", "0", "-ab", str(ab), "-ad",
               str(ad), "-as", "0", "-lw", "1e-7", "-ov", "scene.oct"], cwd=out, stdin=stdin, env=env)
    seconds = time.perf_counter() - t0
    lux = []
    for line in res.splitlines():
        r, g, b = (float(v) for v in line.split()[:3])
        lux.append(EFFICACY * (Y[0] * r + Y[1] * g + Y[2] * b))
    return lux, seconds


def rms_rel(a, ref):
    return math.sqrt(sum((x - y) ** 2 for x, y in zip(a, ref)) / sum(y * y for y in ref))


def time_to(points, level):
    """Log-log interpolation of (seconds, error) points to the error level."""
    pts = sorted(points)
    for (t0, e0), (t1, e1) in zip(pts, pts[1:]):
        if e0 >= level >= e1 and e0 > 0 and e1 > 0 and e0 != e1:
            f = (math.log(e0) - math.log(level)) / (math.log(e0) - math.log(e1))
            return math.exp(math.log(t0) + f * (math.log(t1) - math.log(t0)))
    if pts and pts[0][1] <= level:
        return pts[0][0]  # reached on the first rung: at most that
    return None


def mean_sd(runs):
    """Per point: the mean of the replicates and the standard error of that mean."""
    n = len(runs)
    means = [sum(r[i] for r in runs) / n for i in range(len(runs[0]))]
    var = [sum((r[i] - means[i]) ** 2 for r in runs) / (n - 1) for i in range(len(means))]
    return means, [math.sqrt(v / n) for v in var]


def agreement(q, r):
    """Per point Welch's t of the two replicate means; its expected RMS when the tools agree
    (E t^2 = v / (v - 2) for v Welch-Satterthwaite degrees of freedom, averaged); and the
    difference of the grids' means with its standard error from the replicates' grid means."""
    (mq, sq), (mr, sr) = mean_sd(q), mean_sd(r)
    nq, nr = len(q), len(r)
    t, et2 = [], []
    for i in range(len(mq)):
        vq, vr = sq[i] ** 2, sr[i] ** 2
        t.append((mq[i] - mr[i]) / math.sqrt(max(vq + vr, 1e-300)))
        dof = (vq + vr) ** 2 / max(vq * vq / (nq - 1) + vr * vr / (nr - 1), 1e-300)
        et2.append(dof / (dof - 2) if dof > 2 else float("inf"))
    grid_q = [sum(x) / len(x) for x in q]
    grid_r = [sum(x) / len(x) for x in r]
    gq, gr = sum(grid_q) / nq, sum(grid_r) / nr
    se = math.sqrt(sum((g - gq) ** 2 for g in grid_q) / (nq - 1) / nq + sum((g - gr) ** 2 for g in grid_r) / (nr - 1) / nr)
    # The per-point difference beyond the noise: sqrt(mean d^2 - mean (se_q^2 + se_r^2)).
    d2 = sum((mq[i] - mr[i]) ** 2 for i in range(len(mq))) / len(mq)
    n2 = sum(sq[i] ** 2 + sr[i] ** 2 for i in range(len(mq))) / len(mq)
    return {"excess": math.sqrt(max(0.0, d2 - n2)), "diff_rms": math.sqrt(d2), "noise_rms": math.sqrt(n2), "t": t, "t_rms": math.sqrt(sum(v * v for v in t) / len(t)), "t_rms_expected": math.sqrt(sum(et2) / len(et2)),
            "t_max": max(abs(v) for v in t), "beyond_3": sum(abs(v) > 3 for v in t), "mean_q": gq, "mean_r": gr,
            "mean_diff_se": se, "sd_q": sq, "sd_r": sr, "ref_q": mq, "ref_r": mr}


def report(a, points, q_ladder, q_curve, r_ladder, r_curve, g, times):
    sd_pt = lambda sd, n: math.sqrt(sum(v * v for v in sd) / len(sd)) * math.sqrt(n)
    body = "illum sphere of 5 mm" if a.radiance_luminaire == "point" else "the IES file's luminous opening"
    md = [f"# qmcrad and Radiance on '{a.grid}' of {os.path.relpath(a.scene, ROOT)} ({len(points)} points, {a.threads} threads)",
          "",
          f"Each tool's converged grid: the mean of {a.replicates} runs of its last rung (qmcrad {q_ladder[-1][0]} paths, "
          f"--spp {q_ladder[-1][1]} --gather {q_ladder[-1][2]}; Radiance -ad {r_ladder[-1]}); Radiance's luminaires as "
          f"ies2rad's {body}.",
          "",
          "| | qmcrad | Radiance |", "|---|---:|---:|",
          f"| mean of the converged grid (lx) | {g['mean_q']:.3f} | {g['mean_r']:.3f} |",
          f"| noise of one run of the last rung per point, RMS (lx) | {sd_pt(g['sd_q'], a.replicates):.3f} | "
          f"{sd_pt(g['sd_r'], a.replicates):.3f} |",
] + [f"| time to {lv:g} of its own converged grid (s) | {'n/a' if tq is None else round(tq, 3)} | "
         f"{'n/a' if tr is None else round(tr, 3)} |" for lv, tq, tr in times] + [
          "",
          f"Means differ by {g['mean_q'] - g['mean_r']:+.3f} lx ({100 * (g['mean_q'] / g['mean_r'] - 1):+.3f} %), "
          f"standard error {g['mean_diff_se']:.3f} lx. Per point Welch's t of the two converged grids: RMS {g['t_rms']:.2f} "
          f"(expected {g['t_rms_expected']:.2f} when they agree, from the replicates' degrees of freedom), maximum "
          f"{g['t_max']:.2f}, {g['beyond_3']} of {len(points)} beyond 3. The differences' RMS is {g['diff_rms']:.3f} lx "
          f"against {g['noise_rms']:.3f} lx of noise: {g['excess']:.3f} lx per point beyond it.",
          "Radiance's time over qmcrad's: " + ", ".join(
              f"{tr / tq:.2f} to {lv:g}" if tq and tr else f"n/a to {lv:g}" for lv, tq, tr in times) +
          " (a time is at most the first rung's when that rung is already below the level).",
          "", "| tool | setting | seconds | RMS relative error |", "|---|---|---:|---:|"]
    for (paths, spp, gather), (sec, e) in zip(q_ladder, q_curve):
        md.append(f"| qmcrad | {paths} paths, --spp {spp} --gather {gather} | {sec:.3f} | {e:.4f} |")
    for ad, (sec, e) in zip(r_ladder, r_curve):
        md.append(f"| Radiance | rtrace -I -aa 0 -ab 16 -ad {ad} | {sec:.3f} | {e:.4f} |")
    return "\n".join(md) + "\n"


def compare(a, points, points_csv, refine=None):
    """Both tools' ladders (a.qmcrad_ladder, a.radiance_ladder), each last rung run
    a.replicates times: the agreement of the converged grids, each rung's error against its
    own tool's, and the times to a.levels. Returns (q_ladder, q_curve, r_ladder, r_curve,
    agreement, times)."""
    q_ladder = [tuple(int(v) for v in r.split(":")) for r in a.qmcrad_ladder.split(",")]
    q_runs = []
    for paths, spp, gather in q_ladder[:-1]:
        lux, sec = qmcrad_grid(a.build, a.scene, points_csv, a.out, a.threads, paths, spp, gather, 0, refine)
        q_runs.append((sec, lux))
        print(f"qmcrad {paths} paths, {spp} x {gather}: {sec:.2f} s, mean {sum(lux) / len(lux):.2f} lx", file=sys.stderr)
    q_rep = [qmcrad_grid(a.build, a.scene, points_csv, a.out, a.threads, *q_ladder[-1], seed + 1, refine)[0]
             for seed in range(a.replicates)]
    r_ladder = [int(v) for v in a.radiance_ladder.split(",")]
    r_runs = []
    for ad in r_ladder[:-1]:
        lux, sec = radiance_grid(a.radiance, a.out, points, a.threads, ad)
        r_runs.append((sec, lux))
        print(f"radiance -ad {ad}: {sec:.2f} s, mean {sum(lux) / len(lux):.2f} lx", file=sys.stderr)
    r_rep = []
    for _ in range(a.replicates):
        time.sleep(1.1)  # rtrace -u+ seeds from the clock's second
        r_rep.append(radiance_grid(a.radiance, a.out, points, a.threads, r_ladder[-1])[0])
    g = agreement(q_rep, r_rep)
    q_curve = [(sec, rms_rel(lux, g["ref_q"])) for sec, lux in q_runs]
    r_curve = [(sec, rms_rel(lux, g["ref_r"])) for sec, lux in r_runs]
    levels = [float(v) for v in a.levels.split(",")]
    times = [(lv, time_to(q_curve, lv), time_to(r_curve, lv)) for lv in levels]
    return q_ladder, q_curve, r_ladder, r_curve, g, times


def add_common_arguments(ap, replicates):
    """The options both Radiance benches take: the build, the grid, the threads and the
    replicates of each last rung."""
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--grid", default="work plane")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--replicates", type=int, default=replicates, help="runs of each tool's last rung (other seeds)")


def grid_points_file(a):
    """The grid's points (grid_points) and OUT/points.csv of them, for qmcrad --points."""
    if a.replicates < 3:
        sys.exit("radiance bench: --replicates must be at least 3 (the noise per point comes from them)")
    points = grid_points(a.build, a.scene, a.grid, a.out, a.threads)
    points_csv = os.path.join(a.out, "points.csv")
    with open(points_csv, "w") as f:
        f.write("label,x,y,z,nx,ny,nz\n" + "".join(f"p{i},%r,%r,%r,%r,%r,%r\n" % p for i, p in enumerate(points)))
    print(f"{len(points)} grid points of '{a.grid}' in {os.path.relpath(a.scene, ROOT)}", file=sys.stderr)
    return points, points_csv


def write_outputs(a, stem, text, points, g):
    """OUT/STEM.md (the report) and OUT/STEM.csv (per point both converged grids, their
    standard errors and Welch's t)."""
    open(os.path.join(a.out, stem + ".md"), "w").write(text)
    with open(os.path.join(a.out, stem + ".csv"), "w") as f:
        f.write("x,y,z,qmcrad_lux,radiance_lux,qmcrad_se,radiance_se,t\n")
        for i, p in enumerate(points):
            f.write(f"{p[0]},{p[1]},{p[2]},{g['ref_q'][i]},{g['ref_r'][i]},{g['sd_q'][i]},{g['sd_r'][i]},{g['t'][i]}\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--radiance", required=True, help="Radiance's bin directory (rtrace, oconv, ies2rad)")
    ap.add_argument("--scene", default=os.path.join(ROOT, "data/scenes/office-downlights/scene.toml"))
    ap.add_argument("--out", default=os.path.join(ROOT, "out/radiance-grid"))
    ap.add_argument("--levels", default="0.01,0.005,0.002", help="RMS relative errors to time, comma-separated")
    ap.add_argument("--qmcrad-ladder", default="10000:16:64,20000:16:64,40000:16:64,100000:16:64,200000:32:128,"
                    "500000:32:128,1000000:32:256,4000000:32:256",
                    help="paths:spp:gather rungs; the last, run --replicates times, is the converged grid")
    ap.add_argument("--radiance-ladder", default="16,32,64,128,256,512,1024,2048,4096",
                    help="-ad rungs; the last, run --replicates times, is the converged grid")
    ap.add_argument("--radiance-luminaire", choices=("point", "ies"), default="point",
                    help="point: ies2rad -i, an illum sphere of 5 mm, transparent to indirect rays, as qmcrad's "
                         "light has no body; ies: the file's luminous opening, a light polygon that absorbs and "
                         "shadows what reaches it")
    add_common_arguments(ap, 8)
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    scene, emits = scene_to_radiance(a.scene, a.out)
    if emits:
        sys.exit("radiance_grid: the scene has emissive materials (%s): Radiance's light material does not reflect, "
                 "qmcrad's emitters do; compare light sources only" % ", ".join(sorted(emits)))
    radiance_lights(scene, a.scene, a.out, a.radiance, a.radiance_luminaire)
    points, points_csv = grid_points_file(a)

    q_ladder, q_curve, r_ladder, r_curve, g, times = compare(a, points, points_csv)
    text = report(a, points, q_ladder, q_curve, r_ladder, r_curve, g, times)
    write_outputs(a, "radiance-grid", text, points, g)
    print(text)


if __name__ == "__main__":
    main()
