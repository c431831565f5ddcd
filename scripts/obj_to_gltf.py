#!/usr/bin/env python3
"""A glTF 2.0 copy of an OBJ + MTL scene: the same triangles in the same order, Kd as
baseColorFactor, Ke as emissiveFactor x KHR_materials_emissive_strength, illum 3 as a
mirror (metallic 1, roughness 0, Ks as base colour), and a scene file's cameras as camera
nodes. Written independently of qmcrad's reader and writer, with the standard library
only, so that a test can check that the copy solves to the OBJ's answer.

  scripts/obj_to_gltf.py SCENE.toml|MESH.obj OUT.gltf|OUT.glb [--transform] [--strip-lights]

--transform stores every mesh in a frame of its own (turned a quarter about y, moved) and
undoes that with node matrices of a parent and a child node: integers and powers of two,
so the world coordinates come back bitwise when the OBJ's are exact in float.
--strip-lights writes the emitting materials' primitives without indices (glTF's
non-indexed form), the rest indexed.
"""

import argparse
import base64
import json
import math
import os
import struct
import sys
import tomllib


def read_mtl(path):
    mats, cur = {}, None
    for line in open(path, encoding="utf-8"):
        tok = line.split("#", 1)[0].split()
        if not tok:
            continue
        key = tok[0].lower()
        if key == "newmtl":
            cur = mats.setdefault(" ".join(tok[1:]), {"Kd": [0.5] * 3, "Ke": [0.0] * 3, "Ks": [0.0] * 3, "illum": -1})
        elif cur is not None and key in ("kd", "ke", "ks"):
            v = [float(x) for x in tok[1:4]]
            cur[tok[0][0].upper() + tok[0][1].lower()] = v if len(v) == 3 else v * 3
        elif cur is not None and key == "illum":
            cur["illum"] = int(tok[1])
    return mats


def read_obj(path):
    verts, tris, mats, current = [], [], {}, ""
    for line in open(path, encoding="utf-8"):
        tok = line.split("#", 1)[0].split()
        if not tok:
            continue
        if tok[0] == "v":
            verts.append([float(x) for x in tok[1:4]])
        elif tok[0] == "mtllib":
            mats.update(read_mtl(os.path.join(os.path.dirname(path), " ".join(tok[1:]))))
        elif tok[0] == "usemtl":
            current = " ".join(tok[1:])
        elif tok[0] == "f":
            idx = [int(t.split("/")[0]) for t in tok[1:]]
            idx = [i - 1 if i > 0 else len(verts) + i for i in idx]
            if len(idx) != 3:
                sys.exit(f"obj_to_gltf: {path}: only triangles are copied (a face of {len(idx)})")
            tris.append((idx, current))
    return verts, tris, mats


def look_quaternion(eye, look_at, up):
    """The rotation taking -z to the view direction and +y to up (x, y, z, w)."""
    f = [look_at[k] - eye[k] for k in range(3)]
    n = math.sqrt(sum(c * c for c in f))
    f = [c / n for c in f]
    r = [f[1] * up[2] - f[2] * up[1], f[2] * up[0] - f[0] * up[2], f[0] * up[1] - f[1] * up[0]]
    n = math.sqrt(sum(c * c for c in r))
    r = [c / n for c in r]
    u = [r[1] * f[2] - r[2] * f[1], r[2] * f[0] - r[0] * f[2], r[0] * f[1] - r[1] * f[0]]
    b = [-c for c in f]  # the camera's +z
    m = [[r[0], u[0], b[0]], [r[1], u[1], b[1]], [r[2], u[2], b[2]]]  # columns x, y, z
    t = m[0][0] + m[1][1] + m[2][2]
    if t > 0:
        s = math.sqrt(t + 1) * 2
        return [(m[2][1] - m[1][2]) / s, (m[0][2] - m[2][0]) / s, (m[1][0] - m[0][1]) / s, s / 4]
    if m[0][0] > m[1][1] and m[0][0] > m[2][2]:
        s = math.sqrt(1 + m[0][0] - m[1][1] - m[2][2]) * 2
        return [s / 4, (m[0][1] + m[1][0]) / s, (m[0][2] + m[2][0]) / s, (m[2][1] - m[1][2]) / s]
    if m[1][1] > m[2][2]:
        s = math.sqrt(1 + m[1][1] - m[0][0] - m[2][2]) * 2
        return [(m[0][1] + m[1][0]) / s, s / 4, (m[1][2] + m[2][1]) / s, (m[0][2] - m[2][0]) / s]
    s = math.sqrt(1 + m[2][2] - m[0][0] - m[1][1]) * 2
    return [(m[0][2] + m[2][0]) / s, (m[1][2] + m[2][1]) / s, s / 4, (m[1][0] - m[0][1]) / s]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("scene")
    ap.add_argument("out")
    ap.add_argument("--transform", action="store_true")
    ap.add_argument("--strip-lights", action="store_true")
    a = ap.parse_args()

    cameras, obj = [], a.scene
    if a.scene.endswith(".toml"):
        with open(a.scene, "rb") as f:
            doc = tomllib.load(f)
        if len(doc["meshes"]) != 1:
            sys.exit("obj_to_gltf: one [[meshes]] only")
        obj = os.path.join(os.path.dirname(a.scene), doc["meshes"][0]["file"])
        cameras = doc.get("cameras", [])
    verts, tris, mats = read_obj(obj)

    # The stored frame: p_stored = R^-1 (p - t), with R a quarter turn about y and t exact.
    t = [0.5, 0.25, -2.0]
    def stored(p):
        q = [p[0] - t[0], p[1] - t[1], p[2] - t[2]]
        return [-q[2], q[1], q[0]] if a.transform else p  # R^-1: (x, y, z) -> (-z, y, x)

    names = []
    for _, m in tris:
        if m not in names:
            names.append(m)
    bin_ = bytearray()
    accessors, views, prims = [], [], []

    def add_view(data, target):
        while len(bin_) % 4:
            bin_.append(0)
        views.append({"buffer": 0, "byteOffset": len(bin_), "byteLength": len(data), "target": target})
        bin_.extend(data)
        return len(views) - 1

    # One primitive per run of triangles with the same material, in file order.
    runs = []
    for tri, m in tris:
        if runs and runs[-1][0] == m:
            runs[-1][1].append(tri)
        else:
            runs.append((m, [tri]))
    for m, run in runs:
        mat = mats.get(m, {"Kd": [0.5] * 3, "Ke": [0.0] * 3, "Ks": [0.0] * 3, "illum": -1})
        emits = max(mat["Ke"]) > 0
        if a.strip_lights and emits:
            pts = [stored(verts[i]) for tri in run for i in tri]
            order = None
        else:
            used = sorted({i for tri in run for i in tri})
            local = {v: k for k, v in enumerate(used)}
            pts = [stored(verts[i]) for i in used]
            order = [local[i] for tri in run for i in tri]
        flat = [c for p in pts for c in p]
        if any(struct.unpack("<f", struct.pack("<f", c))[0] != c for c in flat):
            print(f"obj_to_gltf: note: some coordinates of '{m}' are not exact in float", file=sys.stderr)
        pv = add_view(struct.pack(f"<{len(flat)}f", *flat), 34962)
        lo = [min(p[k] for p in pts) for k in range(3)]
        hi = [max(p[k] for p in pts) for k in range(3)]
        accessors.append({"bufferView": pv, "componentType": 5126, "count": len(pts), "type": "VEC3",
                          "min": [struct.unpack("<f", struct.pack("<f", v))[0] for v in lo],
                          "max": [struct.unpack("<f", struct.pack("<f", v))[0] for v in hi]})
        prim = {"attributes": {"POSITION": len(accessors) - 1}, "material": names.index(m)}
        if order is not None:
            iv = add_view(struct.pack(f"<{len(order)}H", *order), 34963)
            accessors.append({"bufferView": iv, "componentType": 5123, "count": len(order), "type": "SCALAR"})
            prim["indices"] = len(accessors) - 1
        prims.append(prim)

    materials = []
    for m in names:
        mat = mats.get(m, {"Kd": [0.5] * 3, "Ke": [0.0] * 3, "Ks": [0.0] * 3, "illum": -1})
        g = {"name": m}
        if mat["illum"] in (3, 5):
            ks = mat["Ks"] if max(mat["Ks"]) > 0 else [1.0] * 3
            g["pbrMetallicRoughness"] = {"baseColorFactor": ks + [1.0], "metallicFactor": 1.0, "roughnessFactor": 0.0}
        else:
            g["pbrMetallicRoughness"] = {"baseColorFactor": mat["Kd"] + [1.0], "metallicFactor": 0.0, "roughnessFactor": 1.0}
        if max(mat["Ke"]) > 0:
            # emissiveFactor is at most 1: the rest is the strength, a power of two so that
            # factor x strength is the Ke back, bitwise.
            s = 2.0 ** max(0, math.ceil(math.log2(max(mat["Ke"]))))
            g["emissiveFactor"] = [c / s for c in mat["Ke"]]
            if s != 1:
                g["extensions"] = {"KHR_materials_emissive_strength": {"emissiveStrength": s}}
        materials.append(g)

    nodes = [{"name": "mesh", "mesh": 0}]
    if a.transform:
        # Parent: the translation t; child: the quarter turn R (columns: R x, R y, R z).
        nodes = [{"name": "placed", "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, t[0], t[1], t[2], 1], "children": [1]},
                 {"name": "turned", "mesh": 0, "matrix": [0, 0, -1, 0, 0, 1, 0, 0, 1, 0, 0, 0, 0, 0, 0, 1]}]
    roots = [0]
    gl_cams = []
    for c in cameras:
        gl_cams.append({"name": c.get("name", f"camera{len(gl_cams)}"), "type": "perspective",
                        "perspective": {"yfov": math.radians(c.get("fov_y", 45.0)),
                                        "aspectRatio": c.get("width", 256) / c.get("height", 256), "znear": 0.001}})
        nodes.append({"name": gl_cams[-1]["name"], "camera": len(gl_cams) - 1, "translation": c["eye"],
                      "rotation": look_quaternion(c["eye"], c["look_at"], c.get("up", [0.0, 1.0, 0.0]))})
        roots.append(len(nodes) - 1)

    doc = {"asset": {"version": "2.0", "generator": "qmcrad scripts/obj_to_gltf.py"}, "scene": 0,
           "scenes": [{"nodes": roots}], "nodes": nodes, "meshes": [{"name": os.path.basename(obj), "primitives": prims}],
           "materials": materials, "accessors": accessors, "bufferViews": views,
           "buffers": [{"byteLength": len(bin_)}]}
    if gl_cams:
        doc["cameras"] = gl_cams
    if any("extensions" in m for m in materials):
        doc["extensionsUsed"] = ["KHR_materials_emissive_strength"]
    if a.out.endswith(".glb"):
        while len(bin_) % 4:
            bin_.append(0)
        doc["buffers"][0]["byteLength"] = len(bin_)
        js = json.dumps(doc, separators=(",", ":")).encode()
        js += b" " * ((4 - len(js) % 4) % 4)
        out = struct.pack("<III", 0x46546C67, 2, 12 + 8 + len(js) + 8 + len(bin_))
        out += struct.pack("<II", len(js), 0x4E4F534A) + js + struct.pack("<II", len(bin_), 0x004E4942) + bytes(bin_)
        open(a.out, "wb").write(out)
    else:
        doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64.b64encode(bytes(bin_)).decode()
        open(a.out, "w", encoding="utf-8").write(json.dumps(doc, indent=1) + "\n")


if __name__ == "__main__":
    main()
