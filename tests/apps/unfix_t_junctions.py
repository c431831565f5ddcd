#!/usr/bin/env python3
"""The negative control of check_viewer.sh's T-junction measure: rewrites a solution's .glb
as the export was before its T-junction constraint, each T-vertex's _RADIANCE the
area-weighted mean of the elements having it as a corner (a T-vertex: a vertex at a dyadic
fraction of another triangle's edge, a finer element's corner on a coarser one's side).

    unfix_t_junctions.py IN.glb OUT.glb
"""
import json, struct, sys
src, dst = sys.argv[1], sys.argv[2]
b = bytearray(open(src, 'rb').read())
jl = struct.unpack_from('<I', b, 12)[0]
doc = json.loads(b[20:20 + jl])
bin_off = 20 + jl + 8
def acc(i):
    a = doc['accessors'][i]; v = doc['bufferViews'][a['bufferView']]
    n = {'SCALAR': 1, 'VEC2': 2, 'VEC3': 3}[a['type']] * a['count']
    fmt = '<%d%s' % (n, 'f' if a['componentType'] == 5126 else 'I')
    off = bin_off + v.get('byteOffset', 0) + a.get('byteOffset', 0)
    return list(struct.unpack_from(fmt, b, off)), off
prims = doc['meshes'][0]['primitives']
pos, _ = acc(prims[0]['attributes']['POSITION'])
rad, rad_off = acc(prims[0]['attributes']['_RADIANCE'])
arrays = doc['meshes'][0]['extras']['qmcrad']['arrays']
tri_rad, _ = acc(arrays['radiance']); tri_area, _ = acc(arrays['area'])
tris = []
for p in prims:
    idx, _ = acc(p['indices'])
    tris += [idx[k:k + 3] for k in range(0, len(idx), 3)]
q = 1e-7
key = lambda p: tuple(round(c / q) for c in p)
P = lambda v: pos[3 * v:3 * v + 3]
at = {}
for v in range(len(pos) // 3): at.setdefault(key(P(v)), []).append(v)
tverts = set()
for t in tris:
    for e in range(3):
        a, c = P(t[e]), P(t[(e + 1) % 3])
        for m in range(1, 6):
            for k in range(1, 1 << m, 2):
                s = k / (1 << m)
                p = [a[i] + s * (c[i] - a[i]) for i in range(3)]
                for v in at.get(key(p), []): tverts.add(v)
sums = {v: [0, 0, 0, 0] for v in tverts}
for f, t in enumerate(tris):
    for v in t:
        if v in sums:
            s = sums[v]; w = tri_area[f]
            for c in range(3): s[c] += w * tri_rad[3 * f + c]
            s[3] += w
for v, s in sums.items():
    if s[3] > 0:
        for c in range(3): rad[3 * v + c] = s[c] / s[3]
struct.pack_into('<%df' % len(rad), b, rad_off, *rad)
open(dst, 'wb').write(b)
print(len(tverts), 'T-vertices changed')
