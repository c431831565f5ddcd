#pragma once
// Reading scenes: Wavefront OBJ + MTL, PLY, OFF and STL (readers of our own: see
// docs/DEPENDENCIES.md for why not OpenMesh's), and the TOML scene file.
// A bare mesh file is a scene too, with a camera framed automatically.
//
// Unusable input throws SceneError naming file and line; usable input with problems
// returns warnings. Nothing is dropped silently: a skipped face is a warning.

#include <string>

#include "qmcrad/scene/scene.hpp"

namespace qmcrad::scene {

/// One mesh file as read: polygons already triangulated (ear clipping, so concave
/// polygons too), each triangle with an index into materials. Material 0 has an empty name:
/// "no material named". A material the file names but does not define (material_defined 0)
/// is resolved by the scene: a scene-file definition, else the mesh's default.
struct MeshData {
  std::vector<Vec3> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<std::uint32_t> triangle_material;
  /// Per triangle, the file's normal at each corner (OBJ vn), or all zero where the file
  /// gives none for the face; empty when the file has no normals at all.
  std::vector<std::array<Vec3, 3>> corner_normals;
  std::vector<Material> materials;
  /// The textures the materials' maps name (their indices are into this), and per set of
  /// texture coordinates per triangle its corners' (s, t) (texture.hpp); empty when
  /// nothing is textured.
  std::vector<Texture> textures;
  std::vector<std::vector<std::array<TexCoord, 3>>> texcoords;
  std::vector<std::uint8_t> material_defined;
  std::vector<Location> material_used_at;  ///< where each material is first named (empty: nowhere in particular)
  /// Per triangle, 1 where the file makes it two-sided (glTF doubleSided); empty: none is.
  std::vector<std::uint8_t> triangle_two_sided;
  /// Named surfaces (OBJ g and o, glTF node names) and per triangle an index into them,
  /// or 0xFFFFFFFF for a triangle in none; both empty when the file names none.
  std::vector<std::string> groups;
  std::vector<std::uint32_t> triangle_group;
  /// The file's own cameras (glTF camera nodes); empty: the file has none.
  std::vector<Camera> cameras;
  /// The file's own light sources (glTF KHR_lights_punctual); empty: none.
  std::vector<Light> lights;
  std::size_t polygons = 0;               ///< faces read (before triangulation)
  std::size_t polygons_triangulated = 0;  ///< faces with more than 3 vertices
  Diagnostics warnings;
};

/// OBJ + MTL. Materials: Kd -> reflectance (default 0.5 grey; channels >= 1 are clamped
/// to 0.999 with a warning), Ke -> emission, and a mirror when illum is 3 or 5 or when
/// Ns >= 1000 with a non-zero Ks; a mirror's reflectance is Ks (or 1 when Ks is absent or
/// zero). Glass when illum is 4, 6, 7 or 9 and Tf (or else 1 - d, or Tr) gives a
/// transmission: a tint of a lossless pane of index Ni (1.52 where Ni is absent or 1), its
/// normal transmittance tint x pane_limit(n) (surface.hpp; clear glass, Tf 0.96, is 0.88).
/// An emitting mirror or glass is taken as a diffuse emitter, with a warning. Vertex
/// normals (vn, named by f v//vn or v/vt/vn) become corner_normals; a face naming a
/// normal the file does not have gets none, with one warning for the file. map_Kd and
/// map_Ke (-o, -s, -clamp read) are the maps of reflectance and emission over vt (as
/// t = 1 - v); map_d makes a cut-out below one half; a missing image is a warning.
MeshData read_obj(const std::string& path);

/// PLY (ascii and binary, either byte order; faces or triangle strips) and OFF (every
/// prefix, ascii or binary). With colors, face colours (or else the mean of the face's
/// vertex colours) become diffuse reflectances, one material per distinct 8-bit colour;
/// without, every face has the default material. PLY vertex normals (nx, ny, nz) become
/// corner_normals.
MeshData read_ply(const std::string& path, bool colors);
MeshData read_off(const std::string& path, bool colors);
/// STL, ascii or binary; equal coordinates become one vertex. STL has no colours.
MeshData read_stl(const std::string& path, bool colors);

/// glTF 2.0: .gltf (buffers and images external or embedded as data URIs) and .glb. The
/// default scene's node tree with its transforms (a mirroring transform keeps the front
/// faces front), TRIANGLES, TRIANGLE_STRIP and TRIANGLE_FAN primitives, indexed or not
/// (points and lines are skipped, with a warning), NORMAL as corner_normals, perspective
/// camera nodes as cameras (512 pixels on the longer side, in the camera's aspect ratio,
/// unless its extras give width and height, as qmcrad's export does).
/// Materials: baseColorFactor -> reflectance (>= 1 is clamped to 0.999 as Kd 1 is) and
/// baseColorTexture its map, emissiveFactor x KHR_materials_emissive_strength -> emission
/// and emissiveTexture its map (any texCoord, KHR_texture_transform, the sampler's wrap and
/// NEAREST), alphaMode MASK (BLEND: MASK at 0.5, with a warning) -> a cut-out of the base
/// colour's alpha, doubleSided -> two-sided, and a mirror
/// when metallic >= 0.99 and roughness <= 0.01 (its reflectance the base colour); other
/// metals are diffuse with a warning, as is every other material extension. A file that
/// requires an extension qmcrad does not read is refused; Draco-compressed primitives
/// (libdraco) and EXT_meshopt_compression's buffer views (libmeshoptimizer) are decoded, and
/// a buffer whose file holds more bytes than its byteLength is read to that length with a
/// warning.
/// Problems are named by JSON pointer (/meshes/0/primitives/1/indices).
MeshData read_gltf(const std::string& path);

/// By extension (.obj, .ply, .off, .stl, .gltf, .glb, case-insensitive).
MeshData read_mesh(const std::string& path, bool colors = false);

struct LoadedScene {
  Scene scene;
  Diagnostics warnings;
};

/// A scene file (.toml) or a bare mesh file, made a Scene. See README.md for
/// the scene file's keys.
LoadedScene load_scene(const std::string& path);

/// The built-in material for faces that name none: diffuse grey 0.5.
Material default_material();

}  // namespace qmcrad::scene
