#!/usr/bin/env python3
"""docs/RESULTS.md's first table in Python: the analytic test on the cube, truncated walks.

Every surface rho = L0 = 1/2, so the exact radiance is 1 everywhere; the table gives
delta sigma, the mean over the K triangles of (L_k - 1)^2, for six sequences and N = 10^3 ..
10^6 paths (M = 29 bounces). The deterministic sequences are one run; the randomised and
pseudo-random ones the mean of 5 replicates, seeded as qmcrad-study seeds them, so every
number equals qmcrad-study analytic's (docs/results/analytic/analytic.csv), digit for digit.

    PYTHONPATH=build/python python3 examples/python/analytic_table.py [--max-paths N] [--check CSV]

About a minute on 2 cores for N up to 10^6. --check compares with a qmcrad-study CSV and
exits 1 on any difference past its 6 printed digits.
"""

import argparse
import csv
import os
import sys

import numpy as np

import qmcrad

SEQUENCES = ["lcg", "icg", "halton", "faure", "sobol", "sobol-owen"]
BOUNCES, REPLICATES = 29, 5
HERE = os.path.dirname(os.path.abspath(__file__))
CUBE = os.path.join(HERE, "..", "..", "data", "scenes", "cube", "scene.toml")


def delta_sigma(scene, sequence, paths, seed):
    s = qmcrad.solve(scene, paths=paths, sequence=sequence, seed=seed, analytic=True, termination="truncated",
                     bounces=BOUNCES, refine="none")
    # The same figure by hand from the per-element radiance: exact L = 1 in every channel.
    by_hand = float(np.mean(np.sum((s.radiance - 1.0) ** 2, axis=1) / 3))
    return s.errors()["delta_sigma"], by_hand


def table(max_paths):
    cube = qmcrad.load_scene(CUBE)
    ns = [n for n in (10**3, 10**4, 10**5, 10**6) if n <= max_paths]
    dims = qmcrad.walk_dimensions(BOUNCES)
    randomised = {s["name"]: s["randomised"] or s["name"] in ("lcg", "icg") for s in qmcrad.sequences()}
    rows = {}
    for seq in SEQUENCES:
        R = REPLICATES if randomised[seq] else 1
        # qmcrad-study seeds replicate r for the largest N of its run (10^6 in RESULTS.md).
        seeds = [qmcrad.replicate_seed(seq, 0, r, R, 10**6, dims) if R > 1 else 0 for r in range(R)]
        for n in ns:
            runs = [delta_sigma(cube, seq, n, seed) for seed in seeds]
            rows[(seq, n)] = float(np.mean([r[0] for r in runs])), float(np.mean([r[1] for r in runs]))
    return ns, rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--max-paths", type=int, default=10**6)
    ap.add_argument("--check", help="a qmcrad-study analytic CSV to compare with")
    a = ap.parse_args()
    ns, rows = table(a.max_paths)
    print("| N | " + " | ".join(SEQUENCES) + " |")
    print("|---|" + "---|" * len(SEQUENCES))
    for n in ns:
        print(f"| 10^{len(str(n)) - 1} | " + " | ".join(f"{rows[(s, n)][0]:.2g}" for s in SEQUENCES) + " |")
    worst = max(abs(ds - hand) / ds for ds, hand in rows.values())
    print(f"\n(delta sigma from the arrays by hand: within {worst:.1e} of the library's)")
    if worst > 1e-9:  # the same sum in another order: rounding only
        sys.exit("delta sigma by hand differs from the library's")
    if a.check:
        bad = 0
        with open(a.check) as f:
            for r in csv.DictReader(f):
                key = (r["sequence"], int(r["paths"]))
                if r["scene"] != "cube" or r["termination"] != "truncated" or key not in rows:
                    continue
                ours, theirs = rows[key][0], float(r["delta_sigma"])
                # The CSV prints 6 significant digits: equal to that rounding.
                if float(f"{ours:.6g}") != theirs:
                    print(f"differs: {key}: {ours:.6g} here, {theirs:.6g} in {a.check}")
                    bad += 1
        print(f"checked against {a.check}: {len(rows) - bad} of {len(rows)} equal")
        sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
