# Imports a qmcrad export in Blender and checks that its colours arrive: run by
# tests/apps/check_blender_import.sh as
#   blender -b --factory-startup --python blender_import.py -- FILE.glb|FILE.ply MIN_COLOURED
# A .glb must arrive with its COLOR_0 as a colour attribute that the material uses; a PLY
# with per-vertex colours. Prints one line; exits 1 when the colours did not arrive.
import sys

import bpy
import numpy

# Debian's Blender 3.4.1 glTF importer uses numpy.bool, which numpy 1.24 (bookworm's)
# removed: the import fails with "module 'numpy' has no attribute 'bool'" (DEPENDENCIES.md).
if "bool" not in numpy.__dict__:
    numpy.bool = bool

path, want = sys.argv[sys.argv.index("--") + 1:][:2]
bpy.ops.wm.read_factory_settings(use_empty=True)
if path.endswith(".glb"):
    bpy.ops.import_scene.gltf(filepath=path)
else:
    bpy.ops.import_mesh.ply(filepath=path)
meshes = [o for o in bpy.context.scene.objects if o.type == "MESH"]
problems = []
if not meshes:
    problems.append("no mesh imported")
coloured = 0
for o in meshes:
    attrs = o.data.color_attributes
    if len(attrs) == 0:
        problems.append(f"{o.name}: no colour attribute")
        continue
    a = attrs[0]
    values = [tuple(d.color[:3]) for d in a.data]
    coloured += sum(1 for v in values if max(v) > 0.01)
    distinct = len({tuple(round(c, 3) for c in v) for v in values})
    print(f"{o.name}: colour attribute '{a.name}' on {a.domain}, {len(values)} values, {distinct} distinct")
    if path.endswith(".glb"):
        # The material must show the attribute: a Color Attribute / Vertex Color node in its tree.
        mats = [s.material for s in o.material_slots if s.material]
        uses = any(n.type in ("VERTEX_COLOR", "ATTRIBUTE") for m in mats if m.use_nodes for n in m.node_tree.nodes)
        if not uses:
            problems.append(f"{o.name}: no material reads the colour attribute")
if coloured < int(want):
    problems.append(f"only {coloured} coloured values (want at least {want})")
print("blender import:", "ok" if not problems else "FAIL: " + "; ".join(problems))
sys.exit(1 if problems else 0)
