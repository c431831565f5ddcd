# Renders an OBJ + MTL scene with Blender's Cycles the way qmcrad models it, for the peer
# benchmark (bench/peer/peer_bench.py). Run inside Blender:
#
#   blender -b --factory-startup -noaudio --python bench/peer/cycles_render.py -- \
#       --obj scene.obj [--gltf model.glb ...] --eye X,Y,Z --look-at X,Y,Z --up X,Y,Z --fov-y DEG \
#       --width W --height H --spp N --threads T --seed S [--flat] --out image.exr --timing t.json
#
# The model, matched to qmcrad's:
#  - every MTL material is a Lambertian (Diffuse BSDF, roughness 0) of colour Kd; Ke adds an
#    Emission shader of strength 1 (Cycles' radiance is then Ke, qmcrad's L0); illum 3 is a
#    perfect mirror of reflectance Ks (Glossy BSDF, sharp);
#  - faces are one-sided as in qmcrad: a face's back (Geometry.Backfacing) is black and
#    emits nothing;
#  - --analytic RHO,L0 gives every non-mirror material reflectance RHO and emission L0 (the
#    furnace of qmcrad-preprocess --analytic);
#  - box pixel filter of 1 px (qmcrad's pixel integral), 30 bounces of every kind, no
#    clamping, no light threshold, no denoising, no adaptive sampling, black world;
#  - the pinhole camera of qmcrad (eye, look-at, up, vertical field of view);
#  - the image is written as linear float OpenEXR: scene-referred radiance, as qmcrad-render
#    writes it;
#  - --gltf files join the OBJ in its frame (glTF's +Y up is turned back: qmcrad reads
#    glTF coordinates as they are), their materials as qmcrad reads them (libscene/src/io/gltf/materials.cpp): a
#    Lambertian of the base colour (factor x texture, the importer's nodes), plus an
#    Emission of the emissive colour (factor x texture x strength), cut out where the alpha
#    is below alphaCutoff (MASK: a Transparent BSDF where Math "greater than" is 0), one-
#    sided unless doubleSided; metal, roughness, normal and occlusion maps are dropped as
#    qmcrad drops them;
#  - --flat shades every face with its face normal (qmcrad-render --flat).
# The timing file gets the seconds of bpy.ops.render.render (scene sync, BVH build and
# render; Blender's start-up is not counted).

import argparse
import json
import math
import os
import sys
import time

import bpy
import numpy
from mathutils import Matrix, Vector

# Debian's Blender 3.4.1 glTF importer uses numpy.bool, which bookworm's numpy 1.24 removed
# (docs/DEPENDENCIES.md; tests/apps/blender_import.py does the same).
if "bool" not in numpy.__dict__:
    numpy.bool = bool


def parse_args():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    p = argparse.ArgumentParser(prog="cycles_render.py")
    vec = lambda s: Vector([float(v) for v in s.split(",")])
    p.add_argument("--obj", required=True)
    p.add_argument("--gltf", action="append", default=[])
    p.add_argument("--flat", action="store_true")
    p.add_argument("--eye", type=vec, required=True)
    p.add_argument("--look-at", type=vec, required=True)
    p.add_argument("--up", type=vec, default=Vector((0, 1, 0)))
    p.add_argument("--fov-y", type=float, required=True)
    p.add_argument("--width", type=int, required=True)
    p.add_argument("--height", type=int, required=True)
    p.add_argument("--spp", type=int, default=256)
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--bounces", type=int, default=30)
    p.add_argument("--analytic", default="")
    p.add_argument("--out", required=True)
    p.add_argument("--timing", default="")
    return p.parse_args(argv)


def read_mtl(path):
    """Materials by name: Kd, Ke, Ks and illum of an MTL file."""
    mats, cur = {}, None
    with open(path) as f:
        for line in f:
            w = line.split()
            if not w or w[0].startswith("#"):
                continue
            if w[0] == "newmtl":
                cur = mats.setdefault(" ".join(w[1:]), {"Kd": (0.8, 0.8, 0.8), "Ke": (0, 0, 0), "Ks": (0, 0, 0), "illum": 1})
            elif cur is not None and w[0] in ("Kd", "Ke", "Ks"):
                v = [float(x) for x in w[1:4]]
                cur[w[0]] = tuple(v if len(v) == 3 else v[:1] * 3)
            elif cur is not None and w[0] == "illum":
                cur["illum"] = int(w[1])
    return mats


def mtl_of(obj_path):
    with open(obj_path) as f:
        for line in f:
            if line.startswith("mtllib"):
                return os.path.join(os.path.dirname(obj_path), line.split(None, 1)[1].strip())
    return ""


def build_material(mat, spec, analytic):
    mat.use_nodes = True
    nt = mat.node_tree
    nt.nodes.clear()
    out = nt.nodes.new("ShaderNodeOutputMaterial")
    mirror = spec["illum"] == 3
    if mirror:
        front = nt.nodes.new("ShaderNodeBsdfGlossy")
        front.distribution = "SHARP"
        front.inputs["Color"].default_value = (*spec["Ks"], 1)
    else:
        rho, emit = spec["Kd"], spec["Ke"]
        if analytic:
            rho, emit = analytic
        diffuse = nt.nodes.new("ShaderNodeBsdfDiffuse")
        diffuse.inputs["Color"].default_value = (*rho, 1)
        diffuse.inputs["Roughness"].default_value = 0.0
        front = diffuse
        if max(emit) > 0:
            emission = nt.nodes.new("ShaderNodeEmission")
            emission.inputs["Color"].default_value = (*emit, 1)
            emission.inputs["Strength"].default_value = 1.0
            add = nt.nodes.new("ShaderNodeAddShader")
            nt.links.new(diffuse.outputs[0], add.inputs[0])
            nt.links.new(emission.outputs[0], add.inputs[1])
            front = add
    nt.links.new(one_sided(nt, front).outputs[0], out.inputs["Surface"])


def one_sided(nt, front):
    """front on a face's front; its back black (absorbs, emits nothing), as qmcrad's
    one-sided faces."""
    black = nt.nodes.new("ShaderNodeBsdfDiffuse")
    black.inputs["Color"].default_value = (0, 0, 0, 1)
    geometry = nt.nodes.new("ShaderNodeNewGeometry")
    mix = nt.nodes.new("ShaderNodeMixShader")
    nt.links.new(geometry.outputs["Backfacing"], mix.inputs["Fac"])
    nt.links.new(front.outputs[0], mix.inputs[1])
    nt.links.new(black.outputs[0], mix.inputs[2])
    return mix


def linked(nt, socket):
    """The output socket feeding socket, or None."""
    for link in nt.links:
        if link.to_socket == socket:
            return link.from_socket
    return None


def feed(nt, source, target):
    """Links what fed source (another node's output) into target, or copies its value."""
    src = linked(nt, source)
    if src is not None:
        nt.links.new(src, target)
    else:
        v = source.default_value
        target.default_value = v if not hasattr(v, "__len__") or len(v) == len(target.default_value) else (*v[:3], 1)


def convert_gltf_material(mat):
    """The importer's Principled BSDF as qmcrad's model of the glTF material."""
    nt = mat.node_tree
    bsdf = next((n for n in nt.nodes if n.type == "BSDF_PRINCIPLED"), None)
    out = next((n for n in nt.nodes if n.type == "OUTPUT_MATERIAL"), None)
    if bsdf is None or out is None:
        return
    diffuse = nt.nodes.new("ShaderNodeBsdfDiffuse")
    diffuse.inputs["Roughness"].default_value = 0.0
    feed(nt, bsdf.inputs["Base Color"], diffuse.inputs["Color"])
    emission = nt.nodes.new("ShaderNodeEmission")
    feed(nt, bsdf.inputs["Emission"], emission.inputs["Color"])
    emission.inputs["Strength"].default_value = bsdf.inputs["Emission Strength"].default_value
    if linked(nt, bsdf.inputs["Emission"]) is not None:
        # A textured emission (a model's glowing details): not light-sampled, or Cycles 3.4
        # (no light tree) spends its light samples on the model's thousands of mostly black
        # emissive triangles, picked by area: at 64 spp on bench/peer/textured.sh's scene the
        # relative RMSE against qmcrad's image was 0.63 with it and 0.092 without. Hit by
        # BSDF rays the emission is still seen and lights the room.
        mat.cycles.sample_as_light = False
    add = nt.nodes.new("ShaderNodeAddShader")
    nt.links.new(diffuse.outputs[0], add.inputs[0])
    nt.links.new(emission.outputs[0], add.inputs[1])
    front = add
    alpha = linked(nt, bsdf.inputs["Alpha"])
    if mat.blend_method in ("CLIP", "BLEND", "HASHED") and alpha is not None:
        # qmcrad: MASK at alphaCutoff (BLEND at 0.5), a surface there or not.
        cut = nt.nodes.new("ShaderNodeMath")
        cut.operation = "GREATER_THAN"
        nt.links.new(alpha, cut.inputs[0])
        cut.inputs[1].default_value = mat.alpha_threshold if mat.blend_method == "CLIP" else 0.5
        clear = nt.nodes.new("ShaderNodeBsdfTransparent")
        mix = nt.nodes.new("ShaderNodeMixShader")
        nt.links.new(cut.outputs[0], mix.inputs["Fac"])
        nt.links.new(clear.outputs[0], mix.inputs[1])
        nt.links.new(front.outputs[0], mix.inputs[2])
        front = mix
    if mat.use_backface_culling:  # not doubleSided
        front = one_sided(nt, front)
    nt.links.new(front.outputs[0], out.inputs["Surface"])
    nt.nodes.remove(bsdf)


def import_gltf(path):
    """A glTF in the OBJ's frame, its materials converted."""
    before = set(bpy.data.objects)
    before_materials = set(bpy.data.materials)
    bpy.ops.import_scene.gltf(filepath=path)
    turn = Matrix.Rotation(math.radians(-90.0), 4, "X")  # the importer's +Y-up to +Z-up, undone
    for obj in set(bpy.data.objects) - before:
        if obj.parent is None:
            obj.matrix_world = turn @ obj.matrix_world
    for mat in set(bpy.data.materials) - before_materials:
        if mat.use_nodes:
            convert_gltf_material(mat)


def main():
    a = parse_args()
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    # The OBJ's own axes (no Y-up conversion): the camera is given in the same frame.
    bpy.ops.wm.obj_import(filepath=a.obj, forward_axis="Y", up_axis="Z")
    specs = read_mtl(mtl_of(a.obj)) if mtl_of(a.obj) else {}
    analytic = None
    if a.analytic:
        rho, l0 = (float(v) for v in a.analytic.split(","))
        analytic = ((rho,) * 3, (l0,) * 3)
    default = {"Kd": (0.8, 0.8, 0.8), "Ke": (0, 0, 0), "Ks": (0, 0, 0), "illum": 1}
    for obj in scene.objects:
        if obj.type != "MESH":
            continue
        if not obj.data.materials:
            obj.data.materials.append(bpy.data.materials.new("default"))
        for mat in obj.data.materials:
            build_material(mat, specs.get(mat.name.split(".")[0], default), analytic)
    for path in a.gltf:
        import_gltf(path)
    if a.flat:
        for obj in scene.objects:
            if obj.type == "MESH":
                for poly in obj.data.polygons:
                    poly.use_smooth = False

    world = bpy.data.worlds.new("black")
    world.use_nodes = True
    world.node_tree.nodes["Background"].inputs["Strength"].default_value = 0.0
    scene.world = world

    cam_data = bpy.data.cameras.new("camera")
    cam_data.sensor_fit = "VERTICAL"
    cam_data.sensor_height = 24.0
    cam_data.lens = 12.0 / math.tan(math.radians(a.fov_y) / 2)
    cam_data.clip_start = 1e-5
    cam_data.clip_end = 1e6
    cam = bpy.data.objects.new("camera", cam_data)
    scene.collection.objects.link(cam)
    forward = (a.look_at - a.eye).normalized()
    right = forward.cross(a.up).normalized()
    up = right.cross(forward)
    m = Matrix.Identity(4)
    for i in range(3):
        m[i][0], m[i][1], m[i][2], m[i][3] = right[i], up[i], -forward[i], a.eye[i]
    cam.matrix_world = m
    scene.camera = cam

    r = scene.render
    r.engine = "CYCLES"
    r.resolution_x, r.resolution_y, r.resolution_percentage = a.width, a.height, 100
    r.pixel_aspect_x = r.pixel_aspect_y = 1
    r.threads_mode = "FIXED"
    r.threads = a.threads
    r.use_persistent_data = False
    r.image_settings.file_format = "OPEN_EXR"
    r.image_settings.color_depth = "32"
    r.image_settings.color_mode = "RGB"
    r.image_settings.exr_codec = "ZIP"
    r.filepath = a.out
    scene.view_settings.view_transform = "Standard"
    scene.view_settings.look = "None"
    scene.view_settings.exposure = 0
    scene.view_settings.gamma = 1

    c = scene.cycles
    c.device = "CPU"
    c.samples = a.spp
    c.use_adaptive_sampling = False
    c.use_denoising = False
    c.seed = a.seed
    c.pixel_filter_type = "BOX"
    c.filter_width = 1.0
    c.max_bounces = c.diffuse_bounces = c.glossy_bounces = a.bounces
    c.transmission_bounces = c.volume_bounces = c.transparent_max_bounces = 0
    if a.gltf:
        c.transparent_max_bounces = a.bounces  # cut-outs are transparent surfaces to Cycles
    c.caustics_reflective = True
    c.caustics_refractive = True
    c.blur_glossy = 0.0
    c.sample_clamp_direct = 0.0
    c.sample_clamp_indirect = 0.0
    c.light_sampling_threshold = 0.0
    c.film_exposure = 1.0
    c.use_animated_seed = False

    t0 = time.perf_counter()
    bpy.ops.render.render(write_still=True)
    seconds = time.perf_counter() - t0
    if a.timing:
        with open(a.timing, "w") as f:
            json.dump({"seconds": seconds, "spp": a.spp, "threads": a.threads, "version": bpy.app.version_string}, f)
    print(f"cycles_render: {a.out} {a.spp} spp in {seconds:.2f} s")


main()
