#!/usr/bin/env python3
"""Every glTF file under the given directories through `qmcrad-mesh check`, as a user would
open them: a Markdown table of how many read cleanly, with warnings, or are refused, and
per refused file the first line of its message (grouped), so that what qmcrad does not yet
read is counted from real files.

    python3 scripts/gltf_sweep.py [--build build] [--json] DIR [DIR ...]

A file whose JSON names asset.version 1.x is counted apart (glTF 1.0 is another format).
Debian's assimp-testmodels package (/usr/share/assimp/models) holds 53 such files; the
Khronos sample models are another source. Exit 0 when it ran, whatever the files did.
"""

import argparse
import collections
import json
import os
import re
import struct
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
VERDICT = {0: "read", 1: "read, with warnings", 2: "refused: invalid", 4: "refused: unreadable"}


def asset_version(path):
    """asset.version from the JSON (a .gltf, or a .glb's first chunk), or None."""
    try:
        with open(path, "rb") as f:
            data = f.read()
        if data[:4] == b"glTF":
            if struct.unpack("<I", data[4:8])[0] == 1:
                return "1.0"  # binary glTF 1.0 (KHR_binary_glTF)
            length, kind = struct.unpack("<II", data[12:20])
            data = data[20:20 + length] if kind == 0x4E4F534A else b"{}"
        return str(json.loads(data.decode("utf-8", "replace")).get("asset", {}).get("version"))
    except (OSError, ValueError, struct.error, AttributeError):
        return None


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dirs", nargs="+")
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--json", action="store_true", help="one JSON object instead of Markdown")
    a = ap.parse_args()
    mesh = os.path.join(a.build, "apps/qmcrad-mesh/qmcrad-mesh")
    files = sorted(os.path.join(d, f) for top in a.dirs for d, _, fs in os.walk(top) for f in fs
                   if f.lower().endswith((".gltf", ".glb")))
    rows, counts, reasons = [], collections.Counter(), collections.Counter()
    for path in files:
        version = asset_version(path)
        if version and version.startswith("1"):
            rows.append((path, "glTF 1.0 (not glTF 2.0)", ""))
            counts["glTF 1.0 (not glTF 2.0)"] += 1
            continue
        r = subprocess.run([mesh, "check", path], capture_output=True, text=True)
        verdict = VERDICT.get(r.returncode, f"exit {r.returncode}")
        counts[verdict] += 1
        message = ""
        if r.returncode >= 2:
            line = next((l for l in r.stderr.splitlines() if "error:" in l), r.stderr.strip())
            message = line.split("error:", 1)[-1].strip().replace(path + ": ", "")
            # The reason without its numbers and pointers' indices, to group alike files.
            reasons[re.sub(r"\d+", "N", re.sub(r"'[^']*'", "'…'", message))] += 1
        rows.append((path, verdict, message))
    if a.json:
        print(json.dumps({"files": len(files), "counts": counts, "reasons": reasons,
                          "rows": [{"file": p, "verdict": v, "message": m} for p, v, m in rows]}, indent=2))
        return
    print(f"{len(files)} glTF files under {', '.join(a.dirs)}\n")
    print("| verdict | files |\n|---|---:|")
    for verdict, n in sorted(counts.items(), key=lambda kv: -kv[1]):
        print(f"| {verdict} | {n} |")
    if reasons:
        print("\n| why refused | files |\n|---|---:|")
        for why, n in sorted(reasons.items(), key=lambda kv: -kv[1]):
            print(f"| {why} | {n} |")
    print("\n| file | verdict | message |\n|---|---|---|")
    for p, v, m in rows:
        print(f"| {os.path.relpath(p, os.path.commonpath(a.dirs))} | {v} | {m} |")


if __name__ == "__main__":
    sys.exit(main())
