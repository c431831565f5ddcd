#include "qmcrad/scene/import.hpp"

#include "../text.hpp"

namespace qmcrad::scene {

MeshData read_mesh(const std::string& path, bool colors) {
  const std::string ext = detail::extension(path);
  if (ext == ".obj") return read_obj(path);
  if (ext == ".ply") return read_ply(path, colors);
  if (ext == ".off") return read_off(path, colors);
  if (ext == ".stl") return read_stl(path, colors);
  if (ext == ".gltf" || ext == ".glb") return read_gltf(path);
  throw detail::unreadable({path, 0}, "unknown mesh file type '" + ext + "' (known: .obj, .ply, .off, .stl, .gltf, .glb)");
}

Material default_material() {
  Material m;
  m.name = "default";
  return m;
}

}  // namespace qmcrad::scene
