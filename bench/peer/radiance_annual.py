#!/usr/bin/env python3
"""A year of daylight: qmcrad's daylight coefficients against Radiance's two-phase method.

    bench/peer/radiance_annual.py --radiance BIN --weather CITY.epw
                                  [--scene data/scenes/office-daylight/scene.toml] [--build build]
                                  [--out out/radiance-annual] [--paths 32000000] [--ad 4096] [--ab 7]
                                  [--threads 2]

The scene's [site] is set to the weather file's; its [[grids]] first grid's points (as
qmcrad makes them) are the sensors. qmcrad: qmcrad-preprocess --daylight-coefficients
(--paths; MF 1 sky, MF 2 suns), then qmcrad-render --weather --grids (the sun's direct
light exact per hour). Radiance (bench/peer/build_radiance.sh builds gendaymtx, rcontrib,
dctimestep and rmtxop besides; give its bin/ as BIN): the same polygons and materials (the
pane its glass of the transmissivity that gives the same normal transmittance), the
weather file as epw2wea writes it (hour - 0.5), gendaymtx -m 1 (MF 1 with its sun spread
over the patches near it), rcontrib -I+ -ab --ab -ad --ad -lw 1e-5 over reinhartb.cal's
bins in the scene's frame (the ground and 145 patches), dctimestep, rmtxop to lux. Both
years' hours at the points: the mean annual illuminance over LM-83's occupied hours
(08:00-18:00), DA300 and sDA300/50%, and per hour the grids' ratio; each tool's seconds.
Writes OUT/radiance-annual.md.
"""

import argparse
import csv
import math
import os
import re
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))  # bench/

import annual_consistency as ac  # noqa: E402  (bench/'s: the weather rows, the scene variant)
import radiance_daylight as rd  # noqa: E402
import radiance_grid as rg  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


def epw_to_wea(epw, wea):
    """The weather file as Radiance's epw2wea writes it (the hour's middle, W/m^2, longitude
    and the time zone's meridian in degrees west); returns the site and the rows' (month,
    day, hours)."""
    (lat, lon, tz), rows = ac.epw_rows(epw)
    loc = open(epw, encoding="latin-1").readline().split(",")
    out = ["place %s" % loc[1].replace(" ", "_"), "latitude %s" % lat, "longitude %.2f" % -lon, "time_zone %.0f" % (-15 * tz),
           "site_elevation %s" % loc[9].strip(), "weather_data_file_units 1"]
    out += ["%d %d %.3f %s %s" % (month, day, hour - 0.5, dn, dh) for _, month, day, hour, dn, dh in rows]
    open(wea, "w").write("\n".join(out) + "\n")
    return (lat, lon, tz), [(month, day, hour - 0.5) for _, month, day, hour, _, _ in rows]


def frame(scene_path):
    """The scene's up and north (its [site]'s)."""
    text = open(scene_path).read()
    vec = lambda key: [float(v) for v in re.search(r"^%s = \[([^\]]*)\]" % key, text, re.M).group(1).split(",")]
    return vec("up"), vec("north")


def radiance_scene(scene_path, out, up):
    """scene.rad (the polygons, the panes as glass) and sky.rad (a glow of 1 for the ground
    and one for the sky, about the scene's up)."""
    scene, _ = rg.scene_to_radiance(scene_path, out)
    rd.glass_materials(scene, out)
    u = " ".join(repr(v) for v in up)
    d = " ".join(repr(-v) for v in up)
    open(os.path.join(out, "sky.rad"), "w").write(
        "void glow groundglow\n0\n0\n4 1 1 1 0\n\ngroundglow source ground\n0\n0\n4 %s 180\n\n"
        "void glow skyglow\n0\n0\n4 1 1 1 0\n\nskyglow source skydome\n0\n0\n4 %s 180\n" % (d, u))


def radiance_year(a, bin_dir, out, points, up, north):
    """Radiance's hours at the points (lx: points x hours) and its seconds."""
    env = dict(os.environ, RAYPATH=".:" + os.path.join(os.path.dirname(bin_dir), "lib"),
               PATH=bin_dir + os.pathsep + os.environ.get("PATH", ""))
    b = lambda name: os.path.join(bin_dir, name)
    t0 = time.perf_counter()
    with open(os.path.join(out, "scene.oct"), "wb") as f:
        subprocess.run([b("oconv"), "scene.rad", "sky.rad"], cwd=out, env=env, stdout=f, check=True)
    with open(os.path.join(out, "sky.smx"), "wb") as f:
        subprocess.run([b("gendaymtx"), "-m", "1", "-of", "weather.wea"], cwd=out, env=env, stdout=f, check=True)
    stdin = "".join("%r %r %r %r %r %r\n" % p for p in points)
    # reinhartb.cal's frame: rN the sky's normal away from it (down), U its north.
    frame_e = "MF=1;rNx=%r;rNy=%r;rNz=%r;Ux=%r;Uy=%r;Uz=%r" % (-up[0], -up[1], -up[2], north[0], north[1], north[2])
    with open(os.path.join(out, "dc.mtx"), "wb") as f:
        subprocess.run([b("rcontrib"), "-I+", "-ab", str(a.ab), "-ad", str(a.ad), "-lw", "1e-5", "-n", str(a.threads), "-fo",
                        "-faf", "-m", "groundglow", "-f", "reinhartb.cal", "-e", frame_e, "-b", "rbin", "-bn", "Nrbins",
                        "-m", "skyglow", "scene.oct"], cwd=out, env=env, input=stdin.encode(), stdout=f, check=True)
    with open(os.path.join(out, "ill.mtx"), "wb") as f:
        p1 = subprocess.Popen([b("dctimestep"), "dc.mtx", "sky.smx"], cwd=out, env=env, stdout=subprocess.PIPE)
        subprocess.run([b("rmtxop"), "-fa", "-c", repr(rg.EFFICACY * rg.Y[0]), repr(rg.EFFICACY * rg.Y[1]),
                        repr(rg.EFFICACY * rg.Y[2]), "-"], cwd=out, env=env, stdin=p1.stdout, stdout=f, check=True)
        p1.wait()
    seconds = time.perf_counter() - t0
    rows = []
    for line in open(os.path.join(out, "ill.mtx")):
        t = line.split()
        if len(t) > 100:
            rows.append([float(v) for v in t])
    if len(rows) != len(points):
        sys.exit("radiance_annual: %d rows of hours from dctimestep, %d points" % (len(rows), len(points)))
    return rows, seconds


def qmcrad_year(a, scene, out):
    pre = os.path.join(a.build, "apps/qmcrad-preprocess/qmcrad-preprocess")
    ren = os.path.join(a.build, "apps/qmcrad-render/qmcrad-render")
    t0 = time.perf_counter()
    rg.run([pre, scene, "-o", os.path.join(out, "dc.sol"), "--daylight-coefficients", "--paths", str(a.paths), "--threads",
            str(a.threads)])
    rg.run([ren, scene, os.path.join(out, "dc.sol"), "--weather", a.weather, "--grids", os.path.join(out, "q"), "--threads",
            str(a.threads)])
    seconds = time.perf_counter() - t0
    name = re.sub(r"[^A-Za-z0-9_-]", "-", a.grid)
    rows = [[float(v) for v in r[3:]] for r in list(csv.reader(open(os.path.join(out, "q", name + "-hourly.csv"))))[1:]]
    return rows, seconds


def metrics(rows, occupied):
    """Per point the mean over the occupied hours and DA300; sDA300/50%."""
    means, da = [], []
    for r in rows:
        v = [r[h] for h in occupied]
        means.append(sum(v) / len(v))
        da.append(sum(1 for x in v if x >= 300) / len(v))
    return means, da, sum(1 for d in da if d >= 0.5) / len(da)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--radiance", required=True, help="Radiance's bin directory (oconv, gendaymtx, rcontrib, dctimestep, rmtxop)")
    ap.add_argument("--weather", required=True, help="an EnergyPlus weather file")
    ap.add_argument("--scene", default=os.path.join(ROOT, "data/scenes/office-daylight/scene.toml"))
    ap.add_argument("--grid", default="work plane")
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--out", default=os.path.join(ROOT, "out/radiance-annual"))
    ap.add_argument("--paths", type=int, default=32000000, help="qmcrad's daylight-coefficient paths")
    ap.add_argument("--ad", type=int, default=4096, help="rcontrib's ambient divisions")
    ap.add_argument("--ab", type=int, default=7, help="rcontrib's ambient bounces")
    ap.add_argument("--threads", type=int, default=2)
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    (lat, lon, tz), hours = epw_to_wea(a.weather, os.path.join(a.out, "weather.wea"))
    up, north = frame(a.scene)
    site = "\n[site]\nlatitude = %r\nlongitude = %r\ntime_zone = %r\nup = %r\nnorth = %r\n" % (lat, lon, tz, up, north)
    # (a uniform sky for the grid points' probe run; --daylight-coefficients leaves it out)
    scene = ac.variant(a.scene, a.out, "scene", site, '\n[sky]\ntype = "uniform"\nilluminance = 10000\n')
    a.grid_points = rg.grid_points(a.build, scene, a.grid, a.out, a.threads)
    radiance_scene(scene, a.out, up)
    q, q_seconds = qmcrad_year(a, scene, a.out)
    r, r_seconds = radiance_year(a, a.radiance, a.out, a.grid_points, up, north)
    occupied = [h for h, (_, _, t) in enumerate(hours) if 8 <= t < 18]
    qm, qda, qsda = metrics(q, occupied)
    rm, rda, rsda = metrics(r, occupied)
    mq, mr = sum(qm) / len(qm), sum(rm) / len(rm)
    rel = [x / y - 1 for x, y in zip(qm, rm) if y > 0]
    lines = ["# qmcrad's daylight coefficients against Radiance's two-phase method", "",
             "%s, %s, %d points; qmcrad %d paths (MF 1 sky, MF 2 suns), Radiance rcontrib -ab %d -ad %d, gendaymtx -m 1."
             % (os.path.basename(a.scene), os.path.basename(a.weather), len(qm), a.paths, a.ab, a.ad), "",
             "| | qmcrad | Radiance |", "|---|---:|---:|",
             "| mean annual illuminance, occupied hours (lx) | %.1f | %.1f |" % (mq, mr),
             "| sDA300/50%% | %.1f%% | %.1f%% |" % (100 * qsda, 100 * rsda),
             "| mean DA300 | %.1f%% | %.1f%% |" % (100 * sum(qda) / len(qda), 100 * sum(rda) / len(rda)),
             "| seconds for the year | %.1f | %.1f |" % (q_seconds, r_seconds), "",
             "Per point the annual means differ by RMS %.2f%%, at most %.2f%%; the grid's by %+.2f%%."
             % (100 * math.sqrt(sum(x * x for x in rel) / len(rel)), 100 * max(abs(x) for x in rel), 100 * (mq / mr - 1))]
    text = "\n".join(lines) + "\n"
    open(os.path.join(a.out, "radiance-annual.md"), "w").write(text)
    print(text)


if __name__ == "__main__":
    main()
