// [[meshes]] of a scene file (internal; tables.hpp): each mesh file read.

#include "tables.hpp"

namespace qmcrad::scene::detail {

namespace {

MeshData read_for_scene(const MeshSpec& spec) {
  try {
    return read_mesh(spec.file, spec.colors);
  } catch (const SceneError& e) {
    // A mesh file that cannot be opened is named with the scene-file line that lists it.
    if (e.kind() == SceneError::Kind::Unreadable && e.where().line == 0 && e.where().file == spec.file &&
        std::string(e.what()).find("cannot open") != std::string::npos)
      throw unreadable(spec.where, "mesh file '" + spec.file + "': " + std::string(e.what()).substr(spec.file.size() + 2));
    throw;
  }
}

}  // namespace

// [[meshes]]: each mesh file read, its warnings kept.
std::vector<std::pair<MeshSpec, MeshData>> read_meshes(const toml::table& root, const std::string& path, Diagnostics& warnings) {
  const std::string dir = detail::directory_of(path);
  std::vector<std::pair<MeshSpec, MeshData>> meshes;
  const toml::node* mesh_list = root.get("meshes");
  if (!mesh_list) throw invalid({path, 0}, "no [[meshes]]: a scene needs at least one mesh file");
  const toml::array* arr = mesh_list->as_array();
  if (!arr || arr->empty()) throw invalid(at(path, *mesh_list), "meshes must be an array of tables ([[meshes]])");
  for (const toml::node& node : *arr) {
    const toml::table& t = table(node, path, "[[meshes]]");
    warn_unknown(t, {"file", "material", "scale", "two_sided", "colors"}, path, "[[meshes]]", warnings);
    MeshSpec spec;
    spec.where = at(path, node);
    const toml::node* file = t.get("file");
    if (!file) throw invalid(spec.where, "[[meshes]] needs a file");
    spec.file = detail::join_path(dir, text(*file, path, "file"));
    if (const toml::node* n = t.get("material")) spec.material = text(*n, path, "material");
    if (const toml::node* n = t.get("scale")) {
      spec.scale = number(*n, path, "scale");
      if (!(spec.scale > 0)) throw invalid(at(path, *n), "scale " + std::to_string(spec.scale) + " must be positive");
    }
    if (const toml::node* n = t.get("two_sided")) spec.two_sided = boolean(*n, path, "two_sided");
    if (const toml::node* n = t.get("colors")) spec.colors = boolean(*n, path, "colors");
    MeshData data = read_for_scene(spec);
    for (auto& w : data.warnings) warnings.push_back(std::move(w));
    data.warnings.clear();
    meshes.emplace_back(std::move(spec), std::move(data));
  }
  return meshes;
}

}  // namespace qmcrad::scene::detail
