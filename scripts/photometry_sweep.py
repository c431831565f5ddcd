#!/usr/bin/env python3
"""Every photometric file (.ies, .ldt, any case) under the given directories read as a scene
file's `ies =` reads it (the Python module's read_photometric), as gltf_sweep.py does for
glTF: a Markdown table of how many are read and refused, by format, photometric type and
symmetry, the reasons for the refusals (grouped), and per file its verdict, flux, rated lamp
flux and light output ratio. For a EULUMDAT file the flux is set against the file's own
light output ratio (line 23) times its first lamp set's flux (both printed rounded by the
makers), the check a reader of the format can make without a second parser.

    python3 scripts/photometry_sweep.py [--build build] [--json] DIR [DIR ...]

The module is build/python's (scripts/test.sh builds it); run with the Python it was built
for (Debian's /usr/bin/python3). Exit 0 when it ran, whatever the files did.
"""

import argparse
import collections
import json
import os
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def ldt_lor(path):
    """A EULUMDAT file's light output ratio (line 23, per cent), or None when it is no number."""
    try:
        with open(path, "rb") as f:
            return float(f.read().decode("latin-1").splitlines()[22].strip().replace(",", "."))
    except (OSError, ValueError, IndexError):
        return None


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dirs", nargs="+")
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--json", action="store_true", help="one JSON object instead of Markdown")
    a = ap.parse_args()
    sys.path.insert(0, os.path.join(a.build, "python"))
    try:
        import qmcrad
    except ImportError as e:
        sys.exit(f"photometry_sweep: error: the Python module is not in {a.build}/python ({e}); build it, and run "
                 "this with the Python it was built for")
    files = sorted(os.path.join(d, f) for top in a.dirs for d, _, fs in os.walk(top) for f in fs
                   if f.lower().endswith((".ies", ".ldt")))
    rows, counts, reasons, kinds = [], collections.Counter(), collections.Counter(), collections.Counter()
    for path in files:
        fmt = "EULUMDAT" if path.lower().endswith(".ldt") else "IES"
        row = {"file": path, "format": fmt}
        try:
            t = qmcrad.read_photometric(path)
        except qmcrad.SceneError as e:
            message = str(e).replace(path + ":", "").strip()
            row.update(verdict="refused", message=message)
            counts[f"{fmt}: refused"] += 1
            # The reason without its line and numbers, to group alike files.
            reasons[re.sub(r"\d+(\.\d+)?", "N", re.sub(r"^\d+: ", "", message))] += 1
            rows.append(row)
            continue
        counts[f"{fmt}: read"] += 1
        kinds[f"{fmt} type {t['type']}, {t['symmetry']}"] += 1
        row.update(verdict="read", type=t["type"], symmetry=t["symmetry"], flux_lm=t["flux_lm"],
                   rated_lumens=t["rated_lumens"], lor=t["lor"])
        if fmt == "EULUMDAT":
            file_lor = ldt_lor(path)
            if file_lor and file_lor > 0 and t["lamp_set_lumens"]:
                row["file_lor_flux"] = file_lor / 100 * t["lamp_set_lumens"][0]
                row["against_file_lor"] = t["flux_lm"] / row["file_lor_flux"] - 1
        rows.append(row)
    if a.json:
        print(json.dumps({"files": len(files), "counts": counts, "kinds": kinds, "reasons": reasons, "rows": rows},
                         indent=2))
        return
    print(f"{len(files)} photometric files under {', '.join(a.dirs)}\n")
    print("| verdict | files |\n|---|---:|")
    for verdict, n in sorted(counts.items()):
        print(f"| {verdict} | {n} |")
    print("\n| read as | files |\n|---|---:|")
    for kind, n in sorted(kinds.items(), key=lambda kv: -kv[1]):
        print(f"| {kind} | {n} |")
    if reasons:
        print("\n| why refused | files |\n|---|---:|")
        for why, n in sorted(reasons.items(), key=lambda kv: -kv[1]):
            print(f"| {why} | {n} |")
    off = [r for r in rows if "against_file_lor" in r]
    if off:
        worst = max(off, key=lambda r: abs(r["against_file_lor"]))
        within = sum(abs(r["against_file_lor"]) <= 0.03 for r in off)
        print(f"\nEULUMDAT flux against the file's LOR x lamp flux: {within} of {len(off)} within 3%, the worst "
              f"{100 * worst['against_file_lor']:+.2f}% ({os.path.relpath(worst['file'])})")
    print("\n| file | verdict | type | symmetry | flux (lm) | rated (lm) | LOR | against the file's LOR | message |")
    print("|---|---|---|---|---:|---:|---:|---:|---|")
    for r in rows:
        if r["verdict"] != "read":
            print(f"| {os.path.relpath(r['file'])} | refused | | | | | | | {r['message']} |")
            continue
        lor = f"{r['lor']:.3f}" if r["lor"] is not None else ""
        vs = f"{100 * r['against_file_lor']:+.2f}%" if "against_file_lor" in r else ""
        print(f"| {os.path.relpath(r['file'])} | read | {r['type']} | {r['symmetry']} | {r['flux_lm']:.1f} | "
              f"{r['rated_lumens']:.0f} | {lor} | {vs} | |")


if __name__ == "__main__":
    main()
