#!/usr/bin/env python3
"""qmcrad against Radiance on a daylit work plane, in one run.

    bench/peer/radiance_daylight.py --radiance BIN [--sky overcast|clear|perez] [--build build]
                                    [--scene bench/scenes/daylit-room/scene.toml] [--out out/radiance-daylight]
                                    [--threads 2] [--levels 0.01,0.005] [--replicates 4]
                                    [--qmcrad-ladder ...] [--radiance-ladder ...]

The side-lit room of bench/scenes/daylit-room (a clear pane of 0.88 in its south window,
walls 0.5, floor 0.3, ceiling 0.7) with a ground of reflectance 0.2, under one of three
skies (--sky), the sun, where there is one, at --sun-altitude and --sun-azimuth (given to
both tools: Radiance's -ang, the scene file's [sky] altitude and azimuth):
  - overcast: the CIE overcast sky of 10 klx, `gensky -c -B`;
  - clear: the CIE clear sky (qmcrad's CIE type 12 is gensky's +s formula) of 15 klx and
    a sun of 70 klx, `gensky +s -B -R` (gensky's sun is a 0.5 degree disc whose radiance it
    sets from -R over a solid angle of 6e-5 sr: qmcrad's sun_diameter 0.5 with the direct
    normal illuminance of that radiance over the disc's own 5.98e-5 sr);
  - perez: the Perez sky of 600 W/m^2 direct normal and 120 W/m^2 diffuse horizontal,
    `gendaylit -W` (with -ang gendaylit takes the Earth's distance of 1 January: the
    scene file gets that date).
Radiance (bench/peer/build_radiance.sh SRC builds rtrace, oconv, gensky and gendaylit;
give its bin/ as BIN) gets the same room: each face a polygon of a `plastic` of its
reflectance, the pane Radiance's `glass` of the transmissivity that gives 0.88 at normal
incidence (its own formula: the model qmcrad's glass is, docs/DAYLIGHT.md), and the sky's
glow with its ground glow. Both read the grid's points (qmcrad by --points at its defaults for the sky, the
window a portal; Radiance by rtrace -I -aa 0 -ab 16: a pure Monte Carlo estimate, as
radiance_grid.py explains). The sky reaches a point only through the window: Radiance
finds it by its ambient samples, qmcrad by the portal.

The ladders, replicates, agreement and times to each level are radiance_grid.py's (the
same functions): per point Welch's t of the two converged grids, each tool's time to an
RMS relative error of its own converged grid, and Radiance's time over qmcrad's. Writes
OUT/radiance-daylight.md and .csv.

To take the two tools' differences apart: --same-sky gives qmcrad Radiance's own sky
(its illuminance as Radiance renders it) and ground (its luminance as the generator
writes it); --no-horizon-blend takes the sky-into-ground blend out of Radiance's sky;
--sky-alone and --sun-alone compare each part (docs/BENCHMARKS.md, "Against a peer:
Radiance in a daylit room").
"""

import argparse
import json
import math
import os
import re
import sys

import subprocess

import radiance_grid as rg

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


def transmissivity(tn, n=1.52):
    """Radiance's glass argument for the normal transmittance tn: one crossing's share t of
    Tn = (1 - r0)^2 t / (1 - r0^2 t^2), r0 = ((n - 1) / (n + 1))^2 (0.9584 for 0.88)."""
    r0 = ((n - 1) / (n + 1)) ** 2
    a = (1 - r0) ** 2
    return 2 * tn / (a + math.sqrt(a * a + 4 * r0 * r0 * tn * tn))


SOLID_5E_5 = 6e-5  # gensky's solid angle of its sun in -R


def disc(diameter_deg):
    """The solid angle of a disc of that angular diameter."""
    return 2 * math.pi * (1 - math.cos(math.radians(diameter_deg / 2)))


def sky_variant(a, out):
    """The bench's scene file with its [sky] replaced by --sky's (and a [site] for the
    sun's frame: z up, north +y, as Radiance's); returns its path and the Radiance sky."""
    base = open(a.scene).read()
    lines, keep, skip = base.splitlines(), [], False
    for line in lines:
        if line.strip().startswith("["):
            skip = line.strip() == "[sky]"
        if not skip:
            keep.append(line)
    text = "\n".join(keep).replace('file = "room.obj"', 'file = "%s"' % os.path.join(os.path.dirname(os.path.abspath(a.scene)), "room.obj"))
    alt, az = a.sun_altitude, a.sun_azimuth
    site = '\n[site]\nlatitude = 52.52\nlongitude = 13.405\ntime_zone = 1\nup = [0, 0, 1]\nnorth = [0, 1, 0]\n'
    ang = ["-ang", repr(alt), repr(az - 180)]  # Radiance's azimuth: degrees west of south
    if a.sky == "overcast":
        sky = '\n[sky]\ntype = "overcast"\nilluminance = 10000\nup = [0, 0, 1]\nground_reflectance = 0.2\n'
        rad = ["gensky", "3", "21", "12", "-c", "-B", repr(10000 / rg.EFFICACY), "-g", "0.2"]
        site = ""
    elif a.sky == "clear":
        horizontal = 70000 * math.sin(math.radians(alt)) / rg.EFFICACY  # gensky -R, W/m^2
        e_dn = horizontal / (SOLID_5E_5 * math.sin(math.radians(alt))) * disc(0.5) * rg.EFFICACY
        sky = ('\n[sky]\ntype = "cie"\ncie_type = 12\naltitude = %r\nazimuth = %r\nilluminance = 15000\nsun = true\n'
               'direct_normal_illuminance = %r\nsun_diameter = 0.5\nground_reflectance = 0.2\n' % (alt, az, e_dn))
        rad = ["gensky"] + ang + ["+s", "-B", repr(15000 / rg.EFFICACY), "-R", repr(horizontal), "-g", "0.2"]
    else:
        sky = ('\n[sky]\ntype = "perez"\ndate = 2026-01-01\naltitude = %r\nazimuth = %r\ndirect_normal_irradiance = 600\n'
               'diffuse_horizontal_irradiance = 120\nground_reflectance = 0.2\n' % (alt, az))
        rad = ["gendaylit"] + ang + ["-W", "600", "120", "-g", "0.2"]
    path = os.path.join(out, "scene-%s.toml" % a.sky)
    open(path, "w").write(text + "\n" + site + sky)
    return path, rad


def glass_materials(scene, out):
    """OUT/scene.rad's materials of the scene file's panes (transmittance) as Radiance's
    glass of the transmissivity that gives the same normal transmittance."""
    rad = open(os.path.join(out, "scene.rad")).read()
    for name, m in scene.get("materials", {}).items():
        if "transmittance" not in m:
            continue
        tn = m["transmittance"]
        tn = tn if isinstance(tn, list) else [tn] * 3
        t = [transmissivity(v, m.get("ior", 1.52)) for v in tn]
        ident = re.sub(r"[^A-Za-z0-9_]", "_", name)
        rad = re.sub(r"void plastic m_%s\n0\n0\n5 [^\n]*\n" % re.escape(ident),
                     "void glass m_%s\n0\n0\n4 %r %r %r %r\n" % (ident, t[0], t[1], t[2], m.get("ior", 1.52)), rad)
    open(os.path.join(out, "scene.rad"), "w").write(rad)


def write_radiance(scene_path, out, bin_dir, generator, no_blend=False):
    """scene.rad (radiance_grid's polygons, the glass materials as Radiance's glass) and
    lights.rad (the generator's sky, its sun and its ground); returns the scene file's table."""
    scene, emits = rg.scene_to_radiance(scene_path, out)
    if emits or scene.get("lights"):
        sys.exit("radiance_daylight: the scene must be lit by its [sky] alone")
    glass_materials(scene, out)
    text = rg.run([os.path.join(bin_dir, generator[0])] + generator[1:])
    text += ("\nskyfunc glow sky_glow\n0\n0\n4 1 1 1 0\n\nsky_glow source sky\n0\n0\n4 0 0 1 180\n\n"
             "skyfunc glow ground_glow\n0\n0\n4 1 1 1 0\n\nground_glow source ground\n0\n0\n4 0 0 -1 180\n")
    open(os.path.join(out, "lights.rad"), "w").write(text)
    for cal in ("skybright.cal", "perezlum.cal"):
        if os.path.exists(os.path.join(out, cal)):
            os.remove(os.path.join(out, cal))
    if no_blend:
        write_unblended(bin_dir, out)
    return scene


def write_unblended(bin_dir, out):
    """Copies of skybright.cal and perezlum.cal in the output directory (first on RAYPATH)
    without their horizon blend: both mix the sky into the ground's brightness with weights
    (Dz + 1.01)^10 and (Dz + 1.01)^-10, so that the sky is 45% ground at the horizon and 10%
    ground 2.9 degrees above it. qmcrad's sky ends at the horizon; a side window sees much
    of the sky near it."""
    lib = os.path.join(os.path.dirname(bin_dir), "lib")
    for cal, blend in (("skybright.cal", r"skybr = wmean\(\(Dz\+1\.01\)\^10,\s*(select\([^)]*\)),\s*\(Dz\+1\.01\)\^-10, A3\);"),
                       ("perezlum.cal", r"skybright = wmean\(\(Dz\+1\.01\)\^10, intersky, \(Dz\+1\.01\)\^-10, A2 \);")):
        text = open(os.path.join(lib, cal)).read()
        unblended = re.sub(blend, lambda m: ("skybr = if(Dz, %s, A3);" % m.group(1)) if cal == "skybright.cal"
                           else "skybright = if(Dz, intersky, A2);", text)
        if unblended == text:
            sys.exit("radiance_daylight: no horizon blend found in %s" % cal)
        open(os.path.join(out, cal), "w").write(unblended)


def sky_illuminance(a):
    """The sky's diffuse horizontal illuminance as qmcrad takes it (its --json sky)."""
    pre = os.path.join(a.build, "apps/qmcrad-preprocess/qmcrad-preprocess")
    out = rg.run([pre, a.scene, "-o", os.path.join(a.out, "probe-json.sol"), "--paths", "1000", "--json"])
    for light in json.loads(out)["lights"]:
        if light.get("name") == "sky":
            return float(light["illuminance_lux"])
    sys.exit("radiance_daylight: no sky in qmcrad-preprocess --json")


def radiance_sky_horizontal(bin_dir, out):
    """The illuminance Radiance's sky alone (no sun, no room) brings to an unobstructed
    horizontal plane: the mean of 1024 rays of rtrace -I -ab 1 -ad 2^20. One such ray
    scatters by 0.3% about the sky's integral under a Perez sky (its circumsolar peak is
    narrow for the ambient sampling); the mean of 1024, by 0.01% (a quadrature of
    perezlum.cal's formula at 4000 x 8000 cells gives 17663.0 lx for the bench's sky;
    the mean, 17661.5 at 16 rays)."""
    text = open(os.path.join(out, "lights.rad")).read()
    if "void light solar" in text:
        text = text[:text.index("void light solar")] + text[text.index("void brightfunc skyfunc"):]
    open(os.path.join(out, "skyonly.rad"), "w").write(text)
    env = dict(os.environ, RAYPATH=".:" + os.path.join(os.path.dirname(bin_dir), "lib"))
    with open(os.path.join(out, "skyonly.oct"), "wb") as f:
        subprocess.run([os.path.join(bin_dir, "oconv"), "skyonly.rad"], cwd=out, env=env, stdout=f, check=True)
    res = rg.run([os.path.join(bin_dir, "rtrace"), "-h", "-I", "-ab", "1", "-ad", "1048576", "-aa", "0", "-as", "0", "skyonly.oct"],
                 cwd=out, stdin="0 0 0 0 0 1\n" * 1024, env=env)
    rows = [[float(v) for v in line.split()[:3]] for line in res.splitlines() if line.strip()]
    return sum(rg.EFFICACY * (rg.Y[0] * r + rg.Y[1] * g + rg.Y[2] * b) for r, g, b in rows) / len(rows)


def radiance_ground(out, sky):
    """The ground's luminance (cd/m^2) in the generator's output: perezlum.cal's A2,
    skybright.cal's A3 (gendaylit's and gensky's ground brightness, W/sr/m^2 visible)."""
    rad = open(os.path.join(out, "lights.rad")).read()
    args = rad.split("void brightfunc skyfunc")[1].split("\n")[3].split()[1:]
    return rg.EFFICACY * float(args[1] if sky == "perez" else args[2])


def same_sky(a):
    """The variant's sky given Radiance's own normalisation: the clear sky's illuminance,
    the Perez sky's diffuse and direct normal illuminances (the latter from gendaylit's
    sun radiance over its 0.533 degree disc) beside its irradiances (which give the
    sky's shape, as gendaylit takes it from them), and the ground's luminance, so that both
    tools see the same sky and ground. qmcrad's ground is rho (E_sky + E_sun) / pi; gendaylit
    takes its E_sky from the CIE intermediate sky's formula (its normsc()/F2), not from the
    Perez sky it writes: for the bench's sky 11.0 klx against 17.7, so that its ground is
    12% darker than the sky and sun it writes would make it. Its luminance is given to
    qmcrad as the ground reflectance that yields it."""
    own = radiance_sky_horizontal(a.radiance, a.out)
    text = open(a.scene).read()
    sin_alt = math.sin(math.radians(a.sun_altitude))
    if a.sky == "clear":
        text = text.replace("illuminance = 15000", "illuminance = %r" % own)
        e_dn = float(re.search(r"direct_normal_illuminance = (\S+)", text).group(1))
    else:
        rad = open(os.path.join(a.out, "lights.rad")).read()
        rs = float(rad.split("void light solar")[1].split("\n")[3].split()[1])
        e_dn = rs * disc(0.533) * rg.EFFICACY
        # Both pairs: the irradiances give the sky's clearness and brightness (gendaylit's),
        # the illuminances its light.
        text = text.replace("diffuse_horizontal_irradiance = 120",
                            "diffuse_horizontal_irradiance = 120\ndirect_normal_illuminance = %r\n"
                            "diffuse_horizontal_illuminance = %r" % (e_dn, own))
    ground = radiance_ground(a.out, a.sky)
    rho = math.pi * ground / (own + e_dn * sin_alt)
    text = text.replace("ground_reflectance = 0.2", "ground_reflectance = %r" % rho)
    open(a.scene, "w").write(text)
    print(f"same sky: qmcrad takes Radiance's {own:.1f} lx and its ground of {ground:.1f} cd/m^2 "
          f"(ground_reflectance {rho:.4f})", file=sys.stderr)


def drop_sun(a):
    """--sky-alone: the sun taken out of both (its light, not its place: the sky and the
    ground keep what the sun gave them), so that the sky's part is compared alone."""
    text = open(a.scene).read()
    text = text.replace("sun = true\n", "") + "sun = false\n"
    # qmcrad's ground is lit by the sky alone then: keep its luminance, Radiance's.
    own = float(re.search(r"(?:\nilluminance|diffuse_horizontal_illuminance) = (\S+)", text).group(1))
    rho = math.pi * radiance_ground(a.out, a.sky) / own
    text = re.sub(r"ground_reflectance = \S+", "ground_reflectance = %r" % rho, text)
    open(a.scene, "w").write(text)
    path = os.path.join(a.out, "lights.rad")
    rad = open(path).read()
    rad = re.sub(r"(void light solar\n0\n0\n3) [^\n]*", r"\1 0 0 0", rad)
    open(path, "w").write(rad)


def drop_sky(a):
    """--sun-alone: the sky's light taken out of both; the ground keeps the sun's part of
    its light, 0.2 of the sun's horizontal illuminance over pi in both."""
    text = open(a.scene).read()
    e_dn = float(re.search(r"direct_normal_illuminance = (\S+)", text).group(1))
    text = re.sub(r"(\nilluminance|diffuse_horizontal_illuminance) = \S+", r"\1 = 1e-9", text)
    text = re.sub(r"ground_reflectance = \S+", "ground_reflectance = 0.2", text)
    open(a.scene, "w").write(text)
    ground = 0.2 * e_dn * math.sin(math.radians(a.sun_altitude)) / math.pi / rg.EFFICACY
    path = os.path.join(a.out, "lights.rad")
    rad = open(path).read()
    head, tail = rad.split("void brightfunc skyfunc")
    lines = tail.split("\n")
    args = lines[3].split()
    if a.sky == "perez":
        args[1], args[2] = "0", repr(ground)  # diffuse normalisation, ground brightness
    else:
        args[2], args[3] = "0", repr(ground)  # zenith brightness, ground brightness
    lines[3] = " ".join(args)
    open(path, "w").write(head + "void brightfunc skyfunc" + "\n".join(lines))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--radiance", required=True, help="Radiance's bin directory (rtrace, oconv, gensky, gendaylit)")
    ap.add_argument("--sky", choices=("overcast", "clear", "perez"), default="overcast")
    ap.add_argument("--sun-altitude", type=float, default=37.7, help="degrees (default: Berlin, 21 March, noon)")
    ap.add_argument("--sun-azimuth", type=float, default=180.0, help="degrees clockwise from north")
    ap.add_argument("--same-sky", action="store_true",
                    help="give qmcrad Radiance's own sky: its measured horizontal illuminance (gensky's clear sky and "
                         "gendaylit's Perez sky are normalised coarsely) and, for Perez, its sun's illuminance")
    ap.add_argument("--no-horizon-blend", action="store_true",
                    help="give Radiance copies of skybright.cal and perezlum.cal without their horizon blend (the sky "
                         "mixed into the ground's brightness near the horizon), which qmcrad's skies do not have")
    ap.add_argument("--sky-alone", action="store_true",
                    help="take the sun's light out of both (the sky and ground keep theirs), to compare the sky's part alone")
    ap.add_argument("--sun-alone", action="store_true",
                    help="take the sky's light out of both (the ground keeps the sun's part), to compare the sun's part alone")
    ap.add_argument("--scene", default=os.path.join(ROOT, "bench/scenes/daylit-room/scene.toml"))
    ap.add_argument("--out", default=os.path.join(ROOT, "out/radiance-daylight"))
    ap.add_argument("--levels", default="0.01,0.005", help="RMS relative errors to time, comma-separated")
    ap.add_argument("--qmcrad-ladder", default="20000:4:16,50000:4:32,100000:4:64,200000:8:64,500000:8:128,2000000:16:128",
                    help="paths:spp:gather rungs; the last, run --replicates times, is the converged grid")
    ap.add_argument("--radiance-ladder", default="256,512,1024,2048,4096,16384",
                    help="-ad rungs; the last, run --replicates times, is the converged grid")
    ap.add_argument("--qmcrad-refine", default="uniform:4",
                    help="qmcrad-preprocess --refine: the room's faces are single quads; under a sky with a sun "
                         "the auto refinement keeps them coarser than the sun patch's reflection (its Perez grid's "
                         "mean 0.10%% below uniform:4's and uniform:6's, which agree to 0.02%%)")
    rg.add_common_arguments(ap, 4)
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    a.scene, generator = sky_variant(a, a.out)
    write_radiance(a.scene, a.out, a.radiance, generator, a.no_horizon_blend)
    if a.same_sky and a.sky != "overcast":
        same_sky(a)
    if a.sun_alone and a.sky != "overcast":
        drop_sky(a)
    if a.sky_alone and not a.same_sky:
        sys.exit("radiance_daylight: --sky-alone needs --same-sky (the ground's luminance is Radiance's)")
    if a.sky_alone and a.sky != "overcast":
        drop_sun(a)
    points, points_csv = rg.grid_points_file(a)

    q_ladder, q_curve, r_ladder, r_curve, g, times = rg.compare(a, points, points_csv, a.qmcrad_refine)
    a.radiance_luminaire = "sky"
    text = rg.report(a, points, q_ladder, q_curve, r_ladder, r_curve, g, times)
    text = text.replace("; Radiance's luminaires as ies2rad's the IES file's luminous opening.",
                        "; the %s sky of %s, the pane Radiance's glass." % (a.sky, " ".join(generator)))
    asked = sky_illuminance(a)
    own = radiance_sky_horizontal(a.radiance, a.out)
    text += (f"\nThe sky alone on an unobstructed horizontal plane: {asked:.1f} lx in qmcrad (what the scene asks), "
             f"{own:.1f} lx in Radiance ({100 * (own / asked - 1):+.2f} %: its own normalisation of the sky).\n")
    rg.write_outputs(a, "radiance-daylight-" + a.sky, text, points, g)
    print(text)


if __name__ == "__main__":
    main()
