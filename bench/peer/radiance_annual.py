#!/usr/bin/env python3
"""A year of daylight: qmcrad's daylight coefficients against Radiance's two-phase method.

    bench/peer/radiance_annual.py --radiance BIN --weather CITY.epw
                                  [--scene data/scenes/office-daylight/scene.toml] [--build build]
                                  [--out out/radiance-annual] [--qmcrad-ladder 250000,1000000,1000000:4:16,4000000:64:256]
                                  [--radiance-ladder 5:1024,7:4096]
                                  [--threads 2] [--reference-hours 24] [--reference-paths 8000000]
                                  [--reference-ad 8192]

The scene's [site] is set to the weather file's; its [[grids]] first grid's points (as
qmcrad makes them) are the sensors. qmcrad: qmcrad-preprocess --daylight-coefficients
(each rung of --qmcrad-ladder's paths; MF 1 sky, a 13x25 sun grid), then qmcrad-render --weather --grids (the sun's direct
light exact per hour). Radiance (bench/peer/build_radiance.sh builds gendaymtx, rcontrib,
dctimestep and rmtxop besides; give its bin/ as BIN): the same polygons and materials (the
pane its glass of the transmissivity that gives the same normal transmittance), the
weather file as epw2wea writes it (hour - 0.5), gendaymtx -m 1 (MF 1 with its sun spread
over the patches near it), rcontrib -I+ -ab AB -ad AD (each rung of --radiance-ladder) -lw 1e-5 over reinhartb.cal's
bins in the scene's frame (the ground and 145 patches), dctimestep, rmtxop to lux. Both
years' hours at the points: the mean annual illuminance over LM-83's occupied hours
(08:00-18:00), DA300 and sDA300/50%, and per hour the grids' ratio; each tool's seconds.

Which is nearer the truth (--reference-hours N, 24 by default): N of the occupied hours
with daylight, evenly through the year, each solved point-in-time by each tool in its own
way (qmcrad: the hour's Perez sky and sun as a scene's [sky], --reference-paths, 64
samples and 256 gather rays a point; Radiance: gendaylit's sky and sun of the hour, turned
into the scene's frame by xform, rtrace -ab 16 -ad --reference-ad), and each tool's year
at those hours against its own solves: the grids' mean ratio and the per point RMS. (The
tools' skies differ by gendaylit's normalisation of its sky and ground: the last row,
Radiance's solves against qmcrad's, says by how much.) Writes OUT/radiance-annual.md.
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
        # (its "unusually bright" warnings, one an hour of some nights' rows, are not kept)
        subprocess.run([b("gendaymtx"), "-m", "1", "-of", "weather.wea"], cwd=out, env=env, stdout=f, stderr=subprocess.DEVNULL,
                       check=True)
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
            str(a.threads)] + (["--spp", str(a.spp), "--gather", str(a.gather)] if a.spp else []))
    seconds = time.perf_counter() - t0
    name = re.sub(r"[^A-Za-z0-9_-]", "-", a.grid)
    rows = [[float(v) for v in r[3:]] for r in list(csv.reader(open(os.path.join(out, "q", name + "-hourly.csv"))))[1:]]
    return rows, seconds


def reference_hours(hours, rows, count):
    """count of the occupied hours with daylight (0-based), evenly spaced through the year."""
    lit = [h for h, (_, _, t) in enumerate(hours) if 8 <= t < 18 and rows[h][5] > 0]
    step = len(lit) / count
    return [lit[int((k + 0.5) * step)] for k in range(count)]


def euler(east, north, up):
    """xform's -rx, -ry, -rz (degrees, applied in that order) taking Radiance's frame (x
    east, y north, z up) to the scene's: R = Rz Ry Rx, its columns the images of +x, +y, +z."""
    R = [[east[i], north[i], up[i]] for i in range(3)]
    beta = -math.asin(max(-1.0, min(1.0, R[2][0])))
    return math.degrees(math.atan2(R[2][1], R[2][2])), math.degrees(beta), math.degrees(math.atan2(R[1][0], R[0][0]))


def qmcrad_hour(a, row, site, points_csv, out):
    """A point-in-time solve of the hour's Perez sky and sun (annual_consistency's): lx at the points."""
    year, month, day, hour, dn, dh = row
    minutes = int(round((hour - 0.5) * 60))
    sky = ('\n[sky]\ntype = "perez"\ndate = %04d-%02d-%02d\ntime = "%02d:%02d"\ndirect_normal_irradiance = %r\n'
           'diffuse_horizontal_irradiance = %r\n' % (year, month, day, minutes // 60, minutes % 60, dn, dh))
    scene = ac.variant(a.scene, out, "pit", site, sky)
    pre = os.path.join(a.build, "apps/qmcrad-preprocess/qmcrad-preprocess")
    ren = os.path.join(a.build, "apps/qmcrad-render/qmcrad-render")
    rg.run([pre, scene, "-o", os.path.join(out, "pit.sol"), "--paths", str(a.reference_paths), "--threads", str(a.threads)])
    rg.run([ren, scene, os.path.join(out, "pit.sol"), "--points", points_csv, "-o", os.path.join(out, "pit.csv"), "--spp", "64",
            "--gather", "256", "--threads", str(a.threads)])
    return [float(r["illuminance_lux"]) for r in csv.DictReader(open(os.path.join(out, "pit.csv")))]


def radiance_hour(a, bin_dir, row, site_rad, frame_xform, out):
    """Radiance's point-in-time solve of the hour: gendaylit's sky and sun (its own
    normalisation), turned into the scene's frame, rtrace -ab 16 -ad --reference-ad: lx."""
    _, month, day, hour, dn, dh = row
    lat, lon, tz = site_rad
    sky = rg.run([os.path.join(bin_dir, "gendaylit"), str(month), str(day), repr(hour - 0.5), "-a", repr(lat), "-o", repr(-lon), "-m",
                  repr(-15 * tz), "-W", repr(dn), repr(dh), "-g", "0.2"])
    sky += ("\nskyfunc glow sky_glow\n0\n0\n4 1 1 1 0\n\nsky_glow source sky\n0\n0\n4 0 0 1 180\n\n"
            "skyfunc glow ground_glow\n0\n0\n4 1 1 1 0\n\nground_glow source ground\n0\n0\n4 0 0 -1 180\n")
    open(os.path.join(out, "hour-sky.rad"), "w").write(sky)
    open(os.path.join(out, "lights.rad"), "w").write("!xform -rx %r -ry %r -rz %r hour-sky.rad\n" % frame_xform)
    lux, _ = rg.radiance_grid(bin_dir, out, a.grid_points, a.threads, a.reference_ad)
    return lux


def errors(got, want):
    """Per sampled hour the grids' mean ratio, and the per point relative errors' RMS over all."""
    ratios, rel = [], []
    for g, w in zip(got, want):
        ratios.append(sum(g) / sum(w))
        rel += [x / y - 1 for x, y in zip(g, w) if y > 0]
    return ratios, math.sqrt(sum(x * x for x in rel) / len(rel))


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
    ap.add_argument("--qmcrad-ladder", default="250000,1000000,1000000:4:16,4000000:64:256",
                    help="qmcrad's daylight-coefficient paths[:samples:gather rays a point], rung by rung (without the "
                         "two: --weather's defaults, 16 and 64)")
    ap.add_argument("--radiance-ladder", default="5:1024,7:4096", help="rcontrib's ambient bounces:divisions, rung by rung")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--reference-hours", type=int, default=24,
                    help="point-in-time solves of this many occupied hours, each tool's own, to measure each year's error (0: none)")
    ap.add_argument("--reference-paths", type=int, default=8000000, help="qmcrad's point-in-time paths")
    ap.add_argument("--reference-ad", type=int, default=8192, help="Radiance's point-in-time ambient divisions (-ab 16)")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    (lat, lon, tz), hours = epw_to_wea(a.weather, os.path.join(a.out, "weather.wea"))
    up, north = frame(a.scene)
    site = "\n[site]\nlatitude = %r\nlongitude = %r\ntime_zone = %r\nup = %r\nnorth = %r\n" % (lat, lon, tz, up, north)
    # (a uniform sky for the grid points' probe run; --daylight-coefficients leaves it out)
    scene = ac.variant(a.scene, a.out, "scene", site, '\n[sky]\ntype = "uniform"\nilluminance = 10000\n')
    a.grid_points = rg.grid_points(a.build, scene, a.grid, a.out, a.threads)
    radiance_scene(scene, a.out, up)
    occupied = [h for h, (_, _, t) in enumerate(hours) if 8 <= t < 18]

    # The references: each tool's point-in-time solves of the sampled hours (kept in
    # OUT/reference, reused by a run of the same settings).
    sampled, q_ref, r_ref = [], [], []
    if a.reference_hours:
        _, rows = ac.epw_rows(a.weather)
        sampled = reference_hours(hours, rows, a.reference_hours)
        ref_dir = os.path.join(a.out, "reference")
        os.makedirs(ref_dir, exist_ok=True)
        points_csv = os.path.join(ref_dir, "points.csv")
        with open(points_csv, "w") as f:
            f.write("x,y,z,nx,ny,nz\n" + "".join("%r,%r,%r,%r,%r,%r\n" % p for p in a.grid_points))
        east = [north[1] * up[2] - north[2] * up[1], north[2] * up[0] - north[0] * up[2], north[0] * up[1] - north[1] * up[0]]
        frame_xform = euler(east, north, up)
        radiance_scene(scene, ref_dir, up)
        for h in sampled:
            for tool, store, solve in (("q%d" % a.reference_paths, q_ref, lambda: qmcrad_hour(a, rows[h], site, points_csv, ref_dir)),
                                       ("r%d" % a.reference_ad, r_ref,
                                        lambda: radiance_hour(a, a.radiance, rows[h], (lat, lon, tz), frame_xform, ref_dir))):
                cache = os.path.join(ref_dir, "%s-%s-%d.txt" % (os.path.basename(a.weather), tool, h + 1))
                if not os.path.exists(cache):
                    open(cache, "w").write("\n".join(repr(v) for v in solve()) + "\n")
                store.append([float(v) for v in open(cache).read().split()])

    mean = lambda v: sum(v) / len(v)
    lines = ["# qmcrad's daylight coefficients against Radiance's two-phase method", "",
             "%s, %s, %d points. qmcrad: MF 1 sky, a 13x25 sun grid, 16 samples and 64 gather rays a point unless a rung says; Radiance: gendaymtx -m 1, "
             "rcontrib over the ground and 145 patches." % (os.path.basename(a.scene), os.path.basename(a.weather),
                                                             len(a.grid_points)), ""]
    head = "| tool, settings | seconds | mean annual illuminance (lx) | mean DA300 | sDA300/50% |"
    rule = "|---|---:|---:|---:|---:|"
    if sampled:
        head += " hours' mean ratio (lowest, highest) | per point RMS |"
        rule += "---:|---:|"
    lines += [head, rule]
    rungs = [("qmcrad", tuple(int(float(x)) for x in p.split(":"))) for p in a.qmcrad_ladder.split(",") if p] + \
            [("Radiance", tuple(int(x) for x in r.split(":"))) for r in a.radiance_ladder.split(",") if r]
    for tool, setting in rungs:
        if tool == "qmcrad":
            a.paths, a.spp, a.gather = setting[0], (setting[1:] + (0, 0))[0], (setting[1:] + (0, 0))[1]
            year, seconds = qmcrad_year(a, scene, a.out)
            label = "qmcrad %.3g paths" % a.paths + (", %d samples, %d gather rays" % (a.spp, a.gather) if a.spp else "")
            ref = q_ref
        else:
            a.ab, a.ad = setting
            year, seconds = radiance_year(a, a.radiance, a.out, a.grid_points, up, north)
            label, ref = "Radiance -ab %d -ad %d" % setting, r_ref
        m, da, sda = metrics(year, occupied)
        row = "| %s | %.1f | %.1f | %.1f%% | %.1f%% |" % (label, seconds, mean(m), 100 * mean(da), 100 * sda)
        if sampled:
            ratios, rms = errors([[year[i][h] for i in range(len(year))] for h in sampled], ref)
            row += " %.4f (%.4f, %.4f) | %.2f%% |" % (mean(ratios), min(ratios), max(ratios), 100 * rms)
        lines.append(row)
    if sampled:
        xr, x_rms = errors(r_ref, q_ref)
        lines += ["", "Each year against its own tool's point-in-time solves of %d occupied hours (evenly through the year): "
                  "qmcrad's of %d paths (64 samples, 256 gather rays a point), Radiance's gendaylit and rtrace -ab 16 -ad %d. "
                  "Radiance's solves against qmcrad's: the grids' mean ratio %.4f (%.4f to %.4f), per point RMS %.2f%% (the "
                  "tools' skies: gendaylit normalises its own)." % (len(sampled), a.reference_paths, a.reference_ad, mean(xr),
                                                                    min(xr), max(xr), 100 * x_rms),
                  "", "Hours: " + ", ".join(str(h + 1) for h in sampled) + "."]
    text = "\n".join(lines) + "\n"
    open(os.path.join(a.out, "radiance-annual.md"), "w").write(text)
    print(text)


if __name__ == "__main__":
    main()
