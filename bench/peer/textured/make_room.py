#!/usr/bin/env python3
"""Writes the textured comparison scene into a directory (bench/peer/textured.sh):

  make_room.py OUT HELMET.glb

room.obj: a closed room 5 x 4 x 6.5 m (y up, faces inward; walls 0.6, floor 0.5, ceiling
0.7) lit by a 0.4 x 0.4 m ceiling panel of radiance 100; lattice.gltf: a 1.6 x 1.6 m white
(0.7) double-sided screen 1.6 m below the panel, alphaMode MASK, its lattice.png a grid of
opaque bars and clear holes, which throws a patterned shadow; and Khronos'
DamagedHelmet (CC BY 4.0), a textured model with an emission texture, on the floor.
scene.toml puts them together with the camera.
"""

import base64
import json
import os
import shutil
import struct
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "scripts"))
from pngfile import png  # noqa: E402

X0, X1, Y0, Y1, Z0, Z1 = -2.5, 2.5, -0.9, 3.1, -2.5, 4.0


def room():
    c = [(x, y, z) for z in (Z0, Z1) for y in (Y0, Y1) for x in (X0, X1)]
    v = "".join(f"v {x} {y} {z}\n" for x, y, z in c)
    # Quads wound counter-clockwise seen from inside (corner k: x = k & 1, y = k >> 1 & 1, z = k >> 2).
    faces = {"floor": [0, 1, 5, 4], "ceiling": [2, 6, 7, 3], "wall": [[0, 4, 6, 2], [1, 3, 7, 5], [0, 2, 3, 1], [4, 5, 7, 6]]}
    h, y = 0.2, Y1 - 0.001
    light = [(-h, y, 0.5 - h), (h, y, 0.5 - h), (h, y, 0.5 + h), (-h, y, 0.5 + h)]
    v += "".join(f"v {a} {b} {c_}\n" for a, b, c_ in light)
    out = "mtllib room.mtl\n" + v
    out += "usemtl floor\nf " + " ".join(str(k + 1) for k in faces["floor"][::-1]) + "\n"
    out += "usemtl ceiling\nf " + " ".join(str(k + 1) for k in faces["ceiling"][::-1]) + "\n"
    for q in faces["wall"]:
        out += "usemtl wall\nf " + " ".join(str(k + 1) for k in q[::-1]) + "\n"
    out += "usemtl light\nf 9 10 11 12\n"  # facing down (-y)
    mtl = ("newmtl floor\nKd 0.5 0.5 0.5\nnewmtl ceiling\nKd 0.7 0.7 0.7\nnewmtl wall\nKd 0.6 0.6 0.6\n"
           "newmtl light\nKd 0 0 0\nKe 100 100 100\n")
    return out, mtl


def lattice():
    n, bar, period = 64, 12, 32
    px = [(255, 255, 255, 255 if (x % period < bar or y % period < bar) else 0) for y in range(n) for x in range(n)]
    h, y = 0.8, 1.5
    pos = [(-h, y, 0.5 - h), (h, y, 0.5 - h), (h, y, 0.5 + h), (-h, y, 0.5 + h)]
    uv = [(0, 0), (1, 0), (1, 1), (0, 1)]
    idx = [0, 2, 1, 0, 3, 2]  # facing down; doubleSided anyway
    blob = bytearray()
    views = []
    for data in (struct.pack("<12f", *[c for p in pos for c in p]), struct.pack("<8f", *[c for p in uv for c in p]),
                 struct.pack("<6H", *idx)):
        views.append({"buffer": 0, "byteOffset": len(blob), "byteLength": len(data)})
        blob += data
        blob += b"\0" * ((4 - len(blob) % 4) % 4)
    doc = {"asset": {"version": "2.0", "generator": "qmcrad bench/peer/textured/make_room.py"},
           "buffers": [{"byteLength": len(blob), "uri": "data:application/octet-stream;base64," + base64.b64encode(bytes(blob)).decode()}],
           "bufferViews": views,
           "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
                          "min": [-h, y, 0.5 - h], "max": [h, y, 0.5 + h]},
                         {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC2"},
                         {"bufferView": 2, "componentType": 5123, "count": 6, "type": "SCALAR"}],
           "images": [{"uri": "lattice.png"}], "samplers": [{"magFilter": 9728}], "textures": [{"source": 0, "sampler": 0}],
           "materials": [{"name": "lattice", "alphaMode": "MASK", "alphaCutoff": 0.5, "doubleSided": True,
                          "pbrMetallicRoughness": {"baseColorFactor": [0.7, 0.7, 0.7, 1], "baseColorTexture": {"index": 0},
                                                   "metallicFactor": 0}}],
           "meshes": [{"name": "lattice", "primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1}, "indices": 2, "material": 0}]}],
           "nodes": [{"name": "lattice", "mesh": 0}], "scenes": [{"nodes": [0]}], "scene": 0}
    return json.dumps(doc, indent=1) + "\n", png(n, n, px)


CAMERA = {"eye": (1.8, 0.6, 3.8), "look_at": (0.0, 0.5, 0.0), "up": (0, 1, 0), "fov_y": 50.0, "width": 256, "height": 192}


def main():
    out, helmet = sys.argv[1], sys.argv[2]
    os.makedirs(out, exist_ok=True)
    obj, mtl = room()
    open(os.path.join(out, "room.obj"), "w").write(obj)
    open(os.path.join(out, "room.mtl"), "w").write(mtl)
    g, image = lattice()
    open(os.path.join(out, "lattice.gltf"), "w").write(g)
    open(os.path.join(out, "lattice.png"), "wb").write(image)
    shutil.copyfile(helmet, os.path.join(out, "DamagedHelmet.glb"))
    c = CAMERA
    toml = ("# The textured comparison scene (bench/peer/textured/make_room.py).\n"
            "[[meshes]]\nfile = \"room.obj\"\n\n[[meshes]]\nfile = \"DamagedHelmet.glb\"\n\n[[meshes]]\nfile = \"lattice.gltf\"\n\n"
            f"[[cameras]]\nname = \"main\"\neye = {list(c['eye'])}\nlook_at = {list(c['look_at'])}\nup = {list(c['up'])}\n"
            f"fov_y = {c['fov_y']}\nwidth = {c['width']}\nheight = {c['height']}\n")
    open(os.path.join(out, "scene.toml"), "w").write(toml)
    print(",".join(str(v) for v in c["eye"]), ",".join(str(v) for v in c["look_at"]), c["fov_y"], c["width"], c["height"])
    return 0


if __name__ == "__main__":
    sys.exit(main())
