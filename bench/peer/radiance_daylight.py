#!/usr/bin/env python3
"""qmcrad against Radiance on a daylit work plane, in one run.

    bench/peer/radiance_daylight.py --radiance BIN [--build build] [--scene bench/scenes/daylit-room/scene.toml]
                                    [--out out/radiance-daylight] [--threads 2] [--levels 0.01,0.005]
                                    [--replicates 4] [--qmcrad-ladder ...] [--radiance-ladder ...]

The side-lit room of bench/scenes/daylit-room (a clear pane of 0.88 in its south window,
walls 0.5, floor 0.3, ceiling 0.7) under the CIE overcast sky of 10 klx with a ground of
reflectance 0.2. Radiance (bench/peer/build_radiance.sh SRC builds rtrace, oconv and
gensky; give its bin/ as BIN) gets the same room: each face a polygon of a `plastic` of its
reflectance, the pane Radiance's `glass` of the transmissivity that gives 0.88 at normal
incidence (its own formula: the model qmcrad's glass is, docs/DAYLIGHT.md), and
`gensky -c -B` of the same diffuse horizontal irradiance with its ground glow (gensky's
-g 0.2). Both read the grid's points (qmcrad by --points at its defaults for the sky, the
window a portal; Radiance by rtrace -I -aa 0 -ab 16: a pure Monte Carlo estimate, as
radiance_grid.py explains). The sky reaches a point only through the window: Radiance
finds it by its ambient samples, qmcrad by the portal.

The ladders, replicates, agreement and times to each level are radiance_grid.py's (the
same functions): per point Welch's t of the two converged grids, each tool's time to an
RMS relative error of its own converged grid, and Radiance's time over qmcrad's. Writes
OUT/radiance-daylight.md and .csv.
"""

import argparse
import math
import os
import re
import sys

import radiance_grid as rg

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


def transmissivity(tn, n=1.52):
    """Radiance's glass argument for the normal transmittance tn: one crossing's share t of
    Tn = (1 - r0)^2 t / (1 - r0^2 t^2), r0 = ((n - 1) / (n + 1))^2 (0.9584 for 0.88)."""
    r0 = ((n - 1) / (n + 1)) ** 2
    a = (1 - r0) ** 2
    return 2 * tn / (a + math.sqrt(a * a + 4 * r0 * r0 * tn * tn))


def write_radiance(scene_path, out, bin_dir):
    """scene.rad (radiance_grid's polygons, the glass materials as Radiance's glass) and
    lights.rad (gensky's overcast sky and its ground); returns the scene file's table."""
    scene, emits = rg.scene_to_radiance(scene_path, out)
    if emits:
        sys.exit("radiance_daylight: the scene has emissive materials; compare the sky alone")
    sky = scene.get("sky", {})
    if sky.get("type") != "overcast" or scene.get("lights"):
        sys.exit("radiance_daylight: the scene's light must be one [sky] of type overcast (gensky -c)")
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
    e_h = float(sky["illuminance"])
    ground = float(sky.get("ground_reflectance", 0))
    text = rg.run([os.path.join(bin_dir, "gensky"), "3", "21", "12", "-c", "-B", repr(e_h / rg.EFFICACY), "-g", repr(ground)])
    text += ("\nskyfunc glow sky_glow\n0\n0\n4 1 1 1 0\n\nsky_glow source sky\n0\n0\n4 0 0 1 180\n\n"
             "skyfunc glow ground_glow\n0\n0\n4 1 1 1 0\n\nground_glow source ground\n0\n0\n4 0 0 -1 180\n")
    open(os.path.join(out, "lights.rad"), "w").write(text)
    return scene


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--radiance", required=True, help="Radiance's bin directory (rtrace, oconv, gensky)")
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--scene", default=os.path.join(ROOT, "bench/scenes/daylit-room/scene.toml"))
    ap.add_argument("--grid", default="work plane")
    ap.add_argument("--out", default=os.path.join(ROOT, "out/radiance-daylight"))
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--levels", default="0.01,0.005", help="RMS relative errors to time, comma-separated")
    ap.add_argument("--qmcrad-ladder", default="20000:4:16,50000:4:32,100000:4:64,200000:8:64,500000:8:128,2000000:16:128",
                    help="paths:spp:gather rungs; the last, run --replicates times, is the converged grid")
    ap.add_argument("--radiance-ladder", default="256,512,1024,2048,4096,16384",
                    help="-ad rungs; the last, run --replicates times, is the converged grid")
    ap.add_argument("--replicates", type=int, default=4, help="runs of each tool's last rung (other seeds)")
    ap.add_argument("--qmcrad-refine", default="uniform:4",
                    help="qmcrad-preprocess --refine: the room's faces are single quads, whose light varies across "
                         "them far more than the auto refinement resolves at these paths (auto: per point 1.5%% RMS "
                         "from Radiance's grid at 10^6 paths; uniform:4, 0.8%%)")
    a = ap.parse_args()
    if a.replicates < 3:
        sys.exit("radiance_daylight: --replicates must be at least 3 (the noise per point comes from them)")
    os.makedirs(a.out, exist_ok=True)
    write_radiance(a.scene, a.out, a.radiance)
    points = rg.grid_points(a.build, a.scene, a.grid, a.out, a.threads)
    points_csv = os.path.join(a.out, "points.csv")
    with open(points_csv, "w") as f:
        f.write("label,x,y,z,nx,ny,nz\n" + "".join(f"p{i},%r,%r,%r,%r,%r,%r\n" % p for i, p in enumerate(points)))
    print(f"{len(points)} grid points of '{a.grid}' in {os.path.relpath(a.scene, ROOT)}", file=sys.stderr)

    q_ladder, q_curve, r_ladder, r_curve, g, times = rg.compare(a, points, points_csv, a.qmcrad_refine)
    a.radiance_luminaire = "sky"
    text = rg.report(a, points, q_ladder, q_curve, r_ladder, r_curve, g, times)
    text = text.replace("; Radiance's luminaires as ies2rad's the IES file's luminous opening.",
                        "; the CIE overcast sky of gensky -c, the pane Radiance's glass.")
    rg.write_outputs(a, "radiance-daylight", text, points, g)
    print(text)


if __name__ == "__main__":
    main()
