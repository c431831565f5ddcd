#!/usr/bin/env python3
"""A year from daylight coefficients against point-in-time solves of its hours, and its cost.

    bench/annual_consistency.py --weather CITY.epw [--scene data/scenes/office-daylight/scene.toml]
                                [--build build] [--out out/annual-consistency] [--paths 2000000] [--dc-paths N]
                                [--hours 1909,4117,8243] [--sky-mf 1] [--sun-grid 13x25] [--threads 2]
                                [--spp 64 --gather 256]

The scene's [site] is replaced by the weather file's (its up and north kept), its [sky] by
each hour's Perez sky (type = "perez", the row's date, the hour's middle, its direct
normal and diffuse horizontal irradiances, gendaylit's way: what the year takes too).
One daylight-coefficient run (qmcrad-preprocess --daylight-coefficients, then
qmcrad-render --weather --hour H for each hour, and once for the whole year) against a
point-in-time run per hour (qmcrad-preprocess, qmcrad-render --grids) of --paths paths
(the coefficients' run, --dc-paths: 16 times as many by default, since its sky patches
and suns share them), both at the grids' default samples. Prints per hour and grid the two means, their
ratio, the per-point RMS and largest relative difference, and the year's seconds over
one point-in-time hour's. Writes OUT/annual-consistency.md.
"""

import argparse
import csv
import math
import os
import re
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)


def run(cmd):
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit("annual_consistency: %s: exit %d\n%s%s" % (" ".join(cmd), r.returncode, r.stdout, r.stderr))
    return r.stdout


def epw_rows(path):
    """The EPW's LOCATION (latitude, longitude, time zone) and its data rows' (year, month,
    day, hour, direct normal, diffuse horizontal irradiance)."""
    lines = open(path, encoding="latin-1").read().splitlines()
    loc = lines[0].split(",")
    rows = []
    started = False
    for line in lines[1:]:
        if line.startswith("DATA PERIODS"):
            started = True
            continue
        if started and line.strip():
            f = line.split(",")
            rows.append((int(f[0]), int(f[1]), int(f[2]), int(f[3]), float(f[14]), float(f[15])))
    return (float(loc[6]), float(loc[7]), float(loc[8])), rows


def variant(scene, out, name, site, sky):
    """The scene file with its [site] and [sky] replaced (paths made absolute)."""
    text = open(scene).read()
    keep, skip = [], False
    for line in text.splitlines():
        if line.strip().startswith("["):
            skip = line.strip() in ("[sky]", "[site]")
        if not skip:
            keep.append(line)
    body = "\n".join(keep)
    base = os.path.dirname(os.path.abspath(scene))
    body = re.sub(r'file = "([^"]+)"', lambda m: 'file = "%s"' % os.path.normpath(os.path.join(base, m.group(1))), body)
    path = os.path.join(out, name + ".toml")
    open(path, "w").write(body + "\n" + site + sky)
    return path


def grid_lux(path):
    return [float(r["illuminance_lux"]) for r in csv.DictReader(open(path))]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--weather", required=True)
    ap.add_argument("--scene", default=os.path.join(ROOT, "data/scenes/office-daylight/scene.toml"))
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--out", default=os.path.join(ROOT, "out/annual-consistency"))
    ap.add_argument("--paths", type=int, default=2000000, help="a point-in-time hour's paths")
    ap.add_argument("--dc-paths", type=int, default=0,
                    help="the daylight-coefficient run's (default 16 x --paths: its suns and patches share them)")
    ap.add_argument("--hours", default="1909,4117,8243", help="hours of the year, 1 to 8760 (default: 21 March 12-13, "
                    "21 June 12-13, 10 December 10-11)")
    ap.add_argument("--sky-mf", type=int, default=1)
    ap.add_argument("--sun-grid", default="13x25", help="qmcrad-preprocess --sun-grid")
    ap.add_argument("--spp", type=int, default=64, help="qmcrad-render --spp of both (the grids' points)")
    ap.add_argument("--gather", type=int, default=256, help="qmcrad-render --gather of both")
    ap.add_argument("--threads", type=int, default=2)
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    pre = os.path.join(a.build, "apps/qmcrad-preprocess/qmcrad-preprocess")
    ren = os.path.join(a.build, "apps/qmcrad-render/qmcrad-render")
    (lat, lon, tz), rows = epw_rows(a.weather)
    text = open(a.scene).read()
    up = re.search(r"^up = (.*)$", text, re.M).group(1)
    north = re.search(r"^north = (.*)$", text, re.M).group(1)
    site = "\n[site]\nlatitude = %r\nlongitude = %r\ntime_zone = %r\nup = %s\nnorth = %s\n" % (lat, lon, tz, up, north)
    dc_scene = variant(a.scene, a.out, "dc", site, "")
    threads = ["--threads", str(a.threads)]
    samples = ["--spp", str(a.spp), "--gather", str(a.gather)]
    t0 = time.perf_counter()
    dc_paths = a.dc_paths or 16 * a.paths
    run([pre, dc_scene, "-o", os.path.join(a.out, "dc.sol"), "--daylight-coefficients", "--paths", str(dc_paths),
         "--sky-mf", str(a.sky_mf), "--sun-grid", a.sun_grid] + threads)
    t_dc = time.perf_counter() - t0
    t0 = time.perf_counter()
    run([ren, dc_scene, os.path.join(a.out, "dc.sol"), "--weather", a.weather, "--grids", os.path.join(a.out, "year")] + threads + samples)
    t_year = time.perf_counter() - t0
    lines = ["# Daylight coefficients against point-in-time solves", "",
             "%s, %s: %d paths a point-in-time hour, %d for the coefficients (sky MF %d, a %s sun grid). The year: %.2f s "
             "of particles and %.2f s for its 8760 hours."
             % (os.path.basename(a.scene), os.path.basename(a.weather), a.paths, dc_paths, a.sky_mf, a.sun_grid, t_dc, t_year),
             "",
             "| hour | date, time | DNI, DHI (W/m^2) | coefficients' mean (lx) | point-in-time mean (lx) | ratio | "
             "per point RMS | largest |", "|---:|---|---:|---:|---:|---:|---:|---:|"]
    t_hours = []
    for h in (int(x) for x in a.hours.split(",")):
        year, month, day, hour, dn, dh = rows[h - 1]
        grid_dir = os.path.join(a.out, "h%04d" % h)
        run([ren, dc_scene, os.path.join(a.out, "dc.sol"), "--weather", a.weather, "--grids", grid_dir, "--hour", str(h)]
            + threads + samples)
        got = grid_lux(os.path.join(grid_dir, "work-plane-h%04d.csv" % h))
        minutes = int(round((hour - 0.5) * 60))
        sky = ('\n[sky]\ntype = "perez"\ndate = %04d-%02d-%02d\ntime = "%02d:%02d"\ndirect_normal_irradiance = %r\n'
               'diffuse_horizontal_irradiance = %r\n' % (year, month, day, minutes // 60, minutes % 60, dn, dh))
        pit = variant(a.scene, a.out, "pit-%d" % h, site, sky)
        t0 = time.perf_counter()
        run([pre, pit, "-o", os.path.join(a.out, "pit.sol"), "--paths", str(a.paths)] + threads)
        run([ren, pit, os.path.join(a.out, "pit.sol"), "--grids", os.path.join(a.out, "pit-%d" % h)] + threads + samples)
        t_hours.append(time.perf_counter() - t0)
        want = grid_lux(os.path.join(a.out, "pit-%d" % h, "work-plane.csv"))
        rel = [g / w - 1 for g, w in zip(got, want) if w > 0]
        rms = math.sqrt(sum(r * r for r in rel) / len(rel))
        mg, mw = sum(got) / len(got), sum(want) / len(want)
        lines.append("| %d | %04d-%02d-%02d %02d:%02d | %.0f, %.0f | %.1f | %.1f | %.4f | %.2f%% | %.2f%% |"
                     % (h, year, month, day, minutes // 60, minutes % 60, dn, dh, mg, mw, mg / mw, 100 * rms,
                        100 * max(abs(r) for r in rel)))
    hour_cost = sum(t_hours) / len(t_hours)
    lines += ["", "One point-in-time hour: %.2f s (particles and grid). The year: %.2f s, %.1f point-in-time hours."
              % (hour_cost, t_dc + t_year, (t_dc + t_year) / hour_cost)]
    text = "\n".join(lines) + "\n"
    open(os.path.join(a.out, "annual-consistency.md"), "w").write(text)
    print(text)


if __name__ == "__main__":
    main()
