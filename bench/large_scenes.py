#!/usr/bin/env python3
"""Benchmark of the particle pass against scene size and against ranks x threads.

    python3 bench/large_scenes.py [--build build] [--work build/large] [--sizes 1e3,1e4,1e5,1e6,4e6]

Generates closed halls (scripts/make_large_scene.py) of each size, runs qmcrad-preprocess
on each in the analytic furnace (rho = 1/2, M = 8 by the default tolerance) on 2 threads,
and prints one Markdown table row per size: load and BVH seconds, paths/s and rays/s,
resident memory (scene, BVH, peak) and the analytic error. Then, on the 10^6-triangle hall,
paths/s for 1 rank x 1 thread (the baseline), 2 ranks x 1 thread (mpirun) and 1 rank x 2
threads (the median of 3 interleaved runs each), as ratios to the baseline measured in the
same run, and checks that the three
solutions are the same (their CSV exports are compared byte for byte).
"""
import argparse
import filecmp
import json
import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)


def run(cmd, **kw):
    r = subprocess.run(cmd, capture_output=True, text=True, **kw)
    if r.returncode != 0:
        sys.exit('large_scenes.py: error: %s: exit %d\n%s' % (' '.join(cmd), r.returncode, r.stderr))
    return r.stdout


def preprocess(tool, scene, out, paths, threads, ranks=1, csv=None):
    cmd = [tool, scene, '--analytic', '-o', out, '--paths', str(paths), '--threads', str(threads), '--json']
    if csv:
        cmd += ['--export-csv', csv]
    if ranks > 1:
        mpirun = shutil.which('mpirun')
        if not mpirun:
            return None
        cmd = [mpirun, '--allow-run-as-root', '--oversubscribe', '-np', str(ranks)] + cmd
    return json.loads(run(cmd))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--build', default=os.path.join(ROOT, 'build'))
    ap.add_argument('--work', default=None)
    ap.add_argument('--sizes', default='1e3,1e4,1e5,1e6,4e6')
    args = ap.parse_args()
    tool = os.path.join(args.build, 'apps', 'qmcrad-preprocess', 'qmcrad-preprocess')
    compare = os.path.join(args.build, 'apps', 'qmcrad-compare', 'qmcrad-compare')
    work = args.work or os.path.join(args.build, 'large')
    os.makedirs(work, exist_ok=True)
    print('| triangles | load s | BVH s | paths | paths/s | rays/s | scene MB | BVH MB | peak MB | peak B/triangle | Δσw |')
    print('|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|')
    halls = {}
    for size in args.sizes.split(','):
        folder = os.path.join(work, 'hall-' + size)
        scene = os.path.join(folder, 'scene.toml')
        if not os.path.exists(scene):
            run([sys.executable, os.path.join(ROOT, 'scripts', 'make_large_scene.py'), '--triangles', size, folder])
        halls[size] = scene
        sol = os.path.join(folder, 'furnace.sol')
        j = preprocess(tool, scene, sol, 200000, 2)
        err = json.loads(run([compare, sol, '--analytic', '--json']))
        m = j['memory_mb']
        print('| %d | %.2f | %.2f | %d | %.3g | %.3g | %.0f | %.0f | %.0f | %.0f | %.2g |' % (
            j['triangles'], j['load_seconds'], j['bvh_seconds'], j['paths'], j['paths_per_second'],
            j['rays_per_second'], m['scene'], m['bvh'], m['peak'], m['peak'] * 2**20 / j['triangles'],
            err['delta_sigma_w']))
        sys.stdout.flush()
    big = halls.get('1e6') or list(halls.values())[-1]
    folder = os.path.dirname(big)
    print()
    print('| ranks x threads | paths/s | ratio to 1 x 1 | same solution |')
    print('|---|---:|---:|---|')
    # Each configuration 3 times, interleaved, the median kept: this machine's timings
    # wander by 20-30% from run to run.
    configs = ((1, 1), (2, 1), (1, 2))
    rates = {c: [] for c in configs}
    for _ in range(3):
        for ranks, threads in configs:
            name = 'p%dt%d' % (ranks, threads)
            j = preprocess(tool, big, os.path.join(folder, name + '.sol'), 200000, threads, ranks,
                           csv=os.path.join(folder, name + '.csv'))
            if j is not None:
                rates[(ranks, threads)].append(j['paths_per_second'])
    median = {c: sorted(v)[len(v) // 2] for c, v in rates.items() if v}
    for ranks, threads in configs:
        if (ranks, threads) not in median:
            print('| %d x %d | (no mpirun) | | |' % (ranks, threads))
            continue
        same = filecmp.cmp(os.path.join(folder, 'p1t1.csv'), os.path.join(folder, 'p%dt%d.csv' % (ranks, threads)),
                           shallow=False)
        print('| %d x %d | %.3g | %.2f | %s |' % (ranks, threads, median[(ranks, threads)],
                                                median[(ranks, threads)] / median[(1, 1)], 'yes' if same else 'NO'))


if __name__ == '__main__':
    main()
