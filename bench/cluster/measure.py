#!/usr/bin/env python3
"""What clusters trade: python3 bench/cluster/measure.py [--build build] [--work DIR]

On the over-tessellated nave (scripts/make_nave.py, 75 488 triangles, two point lights), solves
with --refine none at each of --paths (default 1e5, 1e6, 1e7) per-triangle (--cluster off)
and with clusters of K = 4, 8, 16 (the default), 32 and 64 hits, and prints a Markdown
table: the pieces on which no particle landed (nor on their cluster), the clusters, and
the per-triangle error of the reflected radiance against a converged reference, as the
exports (CSV, PLY, glTF) and the viewer show it: the area-weighted RMS of L_A minus the
reference's, relative to the reference's area-weighted mean, over all triangles and over
the columns' small facets alone. With --render, also the image's relative RMSE at OS 16,
SR 16 against the reference's render (the gather pass, which reads each hit's own element).

The reference: two Owen-scrambled halves of --reference paths (default 1e8) per triangle,
their mean; the RMS of their half-difference is its own error, printed below the table.
"""
import argparse
import csv
import math
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


def run(cmd):
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit('measure.py: error: %s: exit %d\n%s' % (' '.join(cmd), r.returncode, r.stderr))
    return r.stdout


def read_csv(path):
    """Per triangle: (area, mean of L_A's channels)."""
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return [(float(r['area']), (float(r['reflected_r']) + float(r['reflected_g']) + float(r['reflected_b'])) / 3)
            for r in rows]


def error(values, reference, subset):
    return rel([(a, l - reference[i]) for i, (a, l) in enumerate(values)], reference, subset)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--build', default=os.path.join(ROOT, 'build'))
    ap.add_argument('--work', default=os.path.join(ROOT, 'build', 'cluster'))
    ap.add_argument('--paths', default='1e5,1e6,1e7')
    ap.add_argument('--reference', type=float, default=1e8)
    ap.add_argument('--clusters', default='4,8,16,32,64')
    ap.add_argument('--render', action='store_true')
    ap.add_argument('--threads', default='2')
    a = ap.parse_args()
    pre = os.path.join(a.build, 'apps', 'qmcrad-preprocess', 'qmcrad-preprocess')
    render = os.path.join(a.build, 'apps', 'qmcrad-render', 'qmcrad-render')
    compare = os.path.join(a.build, 'apps', 'qmcrad-compare', 'qmcrad-compare')
    os.makedirs(a.work, exist_ok=True)
    triangles = int(run([sys.executable, os.path.join(ROOT, 'scripts', 'make_nave.py'), a.work]))
    scene = os.path.join(a.work, 'scene.toml')

    def solve(name, paths, cluster, extra=()):
        sol, out = os.path.join(a.work, name + '.sol'), os.path.join(a.work, name + '.csv')
        if not os.path.exists(out):
            run([pre, scene, '-o', sol, '--paths', str(int(paths)), '--threads', a.threads, '--refine', 'none',
                 '--cluster', cluster, '--export-csv', out] + list(extra))
        return sol, out

    def image(sol, name, spp='16'):
        exr = os.path.join(a.work, name + '.exr')
        if not os.path.exists(exr):
            run([render, scene, sol, '-o', exr, '--spp', spp, '--gather', '16', '--threads', a.threads])
        return exr

    halves = []
    for k in range(2):
        halves.append(solve('reference%d' % k, a.reference / 2, 'off', ['--sequence', 'sobol-owen', '--seed', str(k + 1)]))
    h = [read_csv(c) for _, c in halves]
    reference = [(h[0][i][1] + h[1][i][1]) / 2 for i in range(triangles)]
    half_diff = [(h[0][i][0], (h[0][i][1] - h[1][i][1]) / 2) for i in range(triangles)]
    with open(os.path.join(a.work, 'nave.obj')) as f:
        materials = []
        current = None
        for line in f:
            if line.startswith('usemtl'):
                current = line.split()[1]
            elif line.startswith('f '):
                materials.append(current)
    everything = range(triangles)
    columns = [i for i in everything if materials[i] == 'column']
    ref_image = None
    if a.render:
        ref_image = image(halves[0][0], 'reference0', '256')
    print('| paths | clusters | unhit pieces | error, all | error, columns |' + (' image |' if a.render else ''))
    print('|---:|---|---:|---:|---:|' + ('---:|' if a.render else ''))
    for paths in [float(p) for p in a.paths.split(',')]:
        for cluster in ['off'] + a.clusters.split(','):
            name = 'p%g-%s' % (paths, cluster)
            sol, out = solve(name, paths, cluster)
            values = read_csv(out)
            unhit = sum(1 for i in everything if values[i][1] == 0)
            row = '| %.0e | %s | %d (%.1f %%) | %.4f | %.4f |' % (
                paths, 'none' if cluster == 'off' else 'K = ' + cluster, unhit, 100.0 * unhit / triangles,
                error(values, reference, everything), error(values, reference, columns))
            if a.render:
                row += ' %.4f |' % float(run([compare, image(sol, name), ref_image, '--metric', 'relative_rmse', '--fail', '1e30', '--warn', '1e30']).strip())
            print(row, flush=True)
    print('\nReference (%.0e paths): its own error (the halves\' half-difference) %.4f over all, %.4f on the '
          'columns.' % (a.reference, rel(half_diff, reference, everything), rel(half_diff, reference, columns)))


def rel(diff, reference, subset):
    num = den = mean = 0.0
    for i in subset:
        a, d = diff[i]
        num += a * d * d
        mean += a * reference[i]
        den += a
    return math.sqrt(num / den) / (mean / den)


if __name__ == '__main__':
    main()
