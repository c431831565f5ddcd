#pragma once
// Exports of a scene's mesh, with or without values per face or vertex: the home of every
// mesh format the toolkit writes (OBJ + MTL, PLY, and glTF binary with its materials,
// textures, cameras and lights, GltfExport). Writes are atomic (files.hpp).

#include <array>
#include <string>
#include <vector>

#include "qmcrad/scene/scene.hpp"

namespace qmcrad::scene {

/// Values per triangle to write with the mesh.
struct FaceValues {
  std::string comment;                     ///< a line for the file's header
  std::string name;                        ///< RGB float properties name_r, name_g, name_b ("": none)
  std::vector<Color> values;               ///< one per triangle when name is set
  std::vector<std::array<int, 3>> colors;  ///< display colours 0..255 per triangle (empty: none)
};

/// An ascii PLY of the mesh (double coordinates) with the face values. Throws
/// std::invalid_argument when a value list does not have one entry per triangle.
std::string ply_text(const Scene& scene, const FaceValues& faces);

/// The same for any triangle mesh (vertices, faces), and optionally per-vertex values
/// (float properties vertex_name_r, _g, _b) and display colours (uchar red, green, blue:
/// what Blender's and MeshLab's PLY readers show; they ignore face colours).
std::string ply_text(const std::vector<Vec3>& vertices, const std::vector<std::array<std::uint32_t, 3>>& triangles,
                     const FaceValues& faces, const std::string& vertex_name = "", const std::vector<Color>& vertex_values = {},
                     const std::vector<std::array<int, 3>>& vertex_colors = {});

/// A triangle mesh to write as glTF 2.0 binary (.glb).
struct GltfExport {
  std::string name;       ///< the mesh's and its node's name
  std::string generator;  ///< asset.generator ("qmcrad" when empty)
  std::vector<Vec3> positions;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  /// Per triangle, an index into materials (empty: material 0 for all), and 1 where the
  /// triangle is two-sided (glTF doubleSided; empty: none is). One primitive is written
  /// per (material, sidedness).
  std::vector<std::uint32_t> triangle_material;
  std::vector<std::uint8_t> triangle_two_sided;
  /// As glTF PBR materials: diffuse (metallic 0, roughness 1, reflectance as base colour,
  /// emission as emissiveFactor x KHR_materials_emissive_strength) or mirrors (metallic 1,
  /// roughness 0): what read_gltf reads back as the same material.
  std::vector<Material> materials;
  /// unlit: KHR_materials_unlit materials of base colour 1, so that what is seen is
  /// COLOR_0 (the solution's radiance), times a material's reflectance_map texture where
  /// it has one (the rest of the material is then unused).
  bool unlit = false;
  /// The textures materials' reflectance_map name (their texcoord and transform unused:
  /// texcoords are the coordinates, transforms applied), embedded as their files' own PNG
  /// or JPEG bytes, else as an uncompressed PNG; and TEXCOORD_0, one per position (empty:
  /// none).
  std::vector<Texture> textures;
  std::vector<TexCoord> texcoords;
  std::vector<Color> vertex_colors;  ///< COLOR_0, float RGB in [0, 1] (glTF's range), one per position (empty: none)
  /// Application-specific vertex attributes (glTF 3.7.2.1: names begin with '_'), float
  /// RGB, one per position, any finite value: e.g. "_RADIANCE".
  std::vector<std::pair<std::string, std::vector<Color>>> vertex_attributes;
  std::vector<Camera> cameras;  ///< camera nodes (perspective, the image's aspect ratio)
  /// KHR_lights_punctual lights on nodes (candela and lux with the colour scaled to a
  /// largest channel of 1: what read_gltf reads back as the same light).
  std::vector<Light> lights;
  std::string extras;  ///< a JSON object: the mesh's extras ("": none)
  /// Per-triangle arrays, in the glb's triangle order (primitives in (material,
  /// sidedness) order, each's triangles in their order): accessors of the binary buffer,
  /// unsigned ints (integer) or floats, `components` values per triangle (1 or 3); each is
  /// named in the mesh's extras as extras[arrays_key]["arrays"][name] = its accessor.
  struct TriangleArray {
    std::string name;
    unsigned components = 1;
    bool integer = false;
    std::vector<double> values;
  };
  std::vector<TriangleArray> triangle_arrays;
  std::string arrays_key = "qmcrad";
};

/// The .glb bytes: one buffer, positions as floats with their bounds, indices as unsigned
/// ints. Throws std::invalid_argument for inconsistent input (sizes, indices, a COLOR_0
/// outside [0, 1], an attribute not finite or not named _..., extras that are not a JSON
/// object, over 4 GiB).
std::vector<unsigned char> glb_bytes(const GltfExport& mesh);
/// Writes them atomically; throws SceneError naming the file when it cannot be written.
void write_glb(const GltfExport& mesh, const std::string& path);
/// A scene's triangles, materials, sidedness and cameras, ready for write_glb.
GltfExport gltf_of(const Scene& scene);

/// Writes the mesh as .obj (+ .mtl beside it: materials by name, mirrors as illum 3,
/// emission as Ke), .glb (gltf_of) or .ply (reflectances as face colours; a scene with
/// lights or mirrors must be written as OBJ or glTF). Throws SceneError naming the file.
void write_mesh(const Scene& scene, const std::string& path);

}  // namespace qmcrad::scene
