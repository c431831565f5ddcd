#!/usr/bin/env python3
"""Writes an over-tessellated nave: python3 scripts/make_nave.py OUT_DIR

The kind of model issue #40 found holes in (a cathedral as shared publicly: 75 000
triangles, most of them small details, two point lights): a closed nave of 30 x 12 x 15 m
whose floor, walls and ceiling are grids of 0.5 m cells (each cut on an alternating
diagonal), with four capped columns of 64 sides and 116 rings (tiny facets, as a scanned or
subdivided model has), lit by two point lights. 75 488 triangles. Writes OUT_DIR/scene.toml,
OUT_DIR/nave.obj and OUT_DIR/nave.mtl. Standard library only; deterministic.
"""
import math
import os
import sys

L, W, H = 30.0, 12.0, 15.0
CELL = 0.5
SIDES, RINGS, RADIUS, COLUMN_H = 64, 116, 0.45, 9.0
COLUMNS = [(7.5, 4.0), (7.5, 8.0), (22.5, 4.0), (22.5, 8.0)]


class Obj:
    def __init__(self, f):
        self.f = f
        self.n = 0
        self.triangles = 0

    def v(self, p):
        self.f.write('v %.6f %.6f %.6f\n' % p)
        self.n += 1
        return self.n

    def tri(self, a, b, c):
        self.f.write('f %d %d %d\n' % (a, b, c))
        self.triangles += 1

    def grid(self, origin, du, dv, nu, nv):
        """A grid of nu x nv cells on origin + i du + j dv, facing du x dv."""
        idx = [[self.v(tuple(origin[k] + i * du[k] + j * dv[k] for k in range(3))) for j in range(nv + 1)]
               for i in range(nu + 1)]
        for i in range(nu):
            for j in range(nv):
                a, b, c, d = idx[i][j], idx[i + 1][j], idx[i + 1][j + 1], idx[i][j + 1]
                if (i + j) % 2:
                    self.tri(a, b, c), self.tri(a, c, d)
                else:
                    self.tri(a, b, d), self.tri(b, c, d)


def main():
    if len(sys.argv) == 2 and sys.argv[1] in ('-h', '--help'):
        print(__doc__.strip())
        return
    if len(sys.argv) != 2 or sys.argv[1].startswith('-'):
        sys.exit('usage: ' + __doc__.splitlines()[0].split(': ', 1)[1])
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, 'nave.obj'), 'w') as f:
        o = Obj(f)
        f.write('mtllib nave.mtl\n')
        nl, nw, nh = int(L / CELL), int(W / CELL), int(H / CELL)
        s = CELL
        f.write('usemtl floor\n')
        o.grid((0, 0, 0), (0, 0, s), (s, 0, 0), nw, nl)  # faces +y
        f.write('usemtl ceiling\n')
        o.grid((0, H, 0), (s, 0, 0), (0, 0, s), nl, nw)  # faces -y
        f.write('usemtl wall\n')
        o.grid((0, 0, 0), (s, 0, 0), (0, s, 0), nl, nh)  # z = 0, faces +z
        o.grid((0, 0, W), (0, s, 0), (s, 0, 0), nh, nl)  # z = W, faces -z
        o.grid((0, 0, 0), (0, s, 0), (0, 0, s), nh, nw)  # x = 0, faces +x
        o.grid((L, 0, 0), (0, 0, s), (0, s, 0), nw, nh)  # x = L, faces -x
        f.write('usemtl column\n')
        for cx, cz in COLUMNS:
            rings = []
            for r in range(RINGS + 1):
                y = COLUMN_H * r / RINGS
                rings.append([o.v((cx + RADIUS * math.cos(2 * math.pi * k / SIDES), y,
                                   cz + RADIUS * math.sin(2 * math.pi * k / SIDES))) for k in range(SIDES)])
            for r in range(RINGS):
                for k in range(SIDES):
                    a, b = rings[r][k], rings[r][(k + 1) % SIDES]
                    c, d = rings[r + 1][(k + 1) % SIDES], rings[r + 1][k]
                    o.tri(a, d, c), o.tri(a, c, b)  # outward
            top = o.v((cx, COLUMN_H, cz))  # the cap, facing up (the base stands on the floor)
            for k in range(SIDES):
                o.tri(top, rings[RINGS][(k + 1) % SIDES], rings[RINGS][k])
    with open(os.path.join(out, 'nave.mtl'), 'w') as f:
        for name, rho in (('floor', 0.35), ('ceiling', 0.6), ('wall', 0.55), ('column', 0.5)):
            f.write('newmtl %s\nKd %g %g %g\n\n' % (name, rho, rho, rho))
    with open(os.path.join(out, 'scene.toml'), 'w') as f:
        f.write('# An over-tessellated nave (scripts/make_nave.py): %d triangles.\n\n' % o.triangles)
        f.write('[[meshes]]\nfile = "nave.obj"\n\n')
        for name, x in (('east', 10.0), ('west', 20.0)):
            f.write('[[lights]]\ntype = "point"\nname = "%s"\nposition = [%g, 10.0, 6.0]\nintensity = 1500\n\n' % (name, x))
        f.write('[[cameras]]\nname = "main"\neye = [2.0, 1.7, 2.0]\nlook_at = [20.0, 4.0, 8.0]\nfov_y = 60.0\n'
                'width = 240\nheight = 160\n')
    print(o.triangles)


if __name__ == '__main__':
    main()
