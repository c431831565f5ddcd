#pragma once
// Exports of a scene's mesh, with or without values per face: the home of every mesh
// format the toolkit writes (OBJ + MTL and PLY now; per-element and per-vertex values and
// glTF next). Writes are atomic (files.hpp).

#include <array>
#include <string>
#include <vector>

#include "qmcrad/scene/scene.hpp"

namespace qmcrad::scene {

/// Values per triangle to write with the mesh.
struct FaceValues {
  std::string comment;                    ///< a line for the file's header
  std::string name;                       ///< RGB float properties name_r, name_g, name_b ("": none)
  std::vector<Color> values;              ///< one per triangle when name is set
  std::vector<std::array<int, 3>> colors;  ///< display colours 0..255 per triangle (empty: none)
};

/// An ascii PLY of the mesh (double coordinates) with the face values. Throws
/// std::invalid_argument when a value list does not have one entry per triangle.
std::string ply_text(const Scene& scene, const FaceValues& faces);

/// The same for any triangle mesh (vertices, faces), and optionally per-vertex values
/// (float properties vertex_name_r, _g, _b).
std::string ply_text(const std::vector<Vec3>& vertices, const std::vector<std::array<std::uint32_t, 3>>& triangles,
                     const FaceValues& faces, const std::string& vertex_name = "",
                     const std::vector<Color>& vertex_values = {});

/// Writes the mesh as .obj (+ .mtl beside it: materials by name, mirrors as illum 3,
/// emission as Ke) or .ply (reflectances as face colours; a scene with lights or mirrors
/// must be written as OBJ). Throws SceneError naming the file.
void write_mesh(const Scene& scene, const std::string& path);

}  // namespace qmcrad::scene
