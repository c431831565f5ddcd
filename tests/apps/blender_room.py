"""Run inside Blender: blender -b --factory-startup --python blender_room.py -- OUT.glb

Makes the room of issue #28 as a user would in Blender 3.4: a closed box (faces flipped to
point in), a point lamp, a spot and an area light, and exports it with the stock glTF
exporter, Punctual Lights on. glTF has no area lights: the exporter drops that one."""

import math
import sys

import bpy

out = sys.argv[sys.argv.index("--") + 1]
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.mesh.primitive_cube_add(size=1)
room = bpy.context.active_object
room.name = "Room"
room.scale = (4.0, 3.0, 2.5)
room.location = (0, 0, 1.25)
bpy.ops.object.transform_apply(scale=True)
bpy.ops.object.mode_set(mode="EDIT")
bpy.ops.mesh.select_all(action="SELECT")
bpy.ops.mesh.flip_normals()
bpy.ops.object.mode_set(mode="OBJECT")
white = bpy.data.materials.new("white")
white.use_nodes = True
white.node_tree.nodes["Principled BSDF"].inputs["Base Color"].default_value = (0.8, 0.8, 0.8, 1)
white.node_tree.nodes["Principled BSDF"].inputs["Metallic"].default_value = 0.0
room.data.materials.append(white)

lamp = bpy.data.lights.new("Lamp", type="POINT")
lamp.energy = 100.0  # W
obj = bpy.data.objects.new("Lamp", lamp)
obj.location = (0.5, 0.5, 2.0)
bpy.context.collection.objects.link(obj)

spot = bpy.data.lights.new("Spot", type="SPOT")
spot.energy = 200.0
spot.spot_size = math.radians(60)
spot.spot_blend = 0.3
obj = bpy.data.objects.new("Spot", spot)
obj.location = (-1.0, 0.0, 2.3)  # a light points down its local -Z: unrotated it points down
bpy.context.collection.objects.link(obj)

area = bpy.data.lights.new("Panel", type="AREA")
area.energy = 50.0
obj = bpy.data.objects.new("Panel", area)
obj.location = (1.0, -0.5, 2.45)
bpy.context.collection.objects.link(obj)

bpy.ops.export_scene.gltf(filepath=out, export_format="GLB", export_lights=True)
print("blender room: wrote", out)
