// The TOML scene file, and a bare mesh file as a scene (import.hpp: load_scene). The keys
// are a contract (README.md, "Scenes"); each table is read in a file of its own
// (scene_file/tables.hpp lists them), in this order.

#include <toml++/toml.h>

#include <algorithm>
#include <map>

#include "qmcrad/scene/import.hpp"
#include "tables.hpp"

namespace qmcrad::scene {

using namespace detail;  // the scene file's tables and values

namespace {

LoadedScene load_scene_file(const std::string& path) {
  const std::string content = detail::read_file(path);
  const std::string_view body = detail::require_text(content, path, "TOML");
  toml::table root;
  try {
    root = toml::parse(body, std::string_view{path});
  } catch (const toml::parse_error& e) {
    throw invalid({path, static_cast<std::size_t>(e.source().begin.line)}, std::string(e.description()));
  }
  LoadedScene out;
  Diagnostics& warnings = out.warnings;
  warn_unknown(root, {"meshes", "materials", "lights", "sky", "grids", "cameras", "solver", "render"}, path, "the scene file",
               warnings);

  std::map<std::string, Override> overrides = read_materials(root, path, warnings);
  const std::vector<std::pair<MeshSpec, MeshData>> meshes = read_meshes(root, path, warnings);
  out.scene = assemble(path, meshes, warnings, overrides);
  set_lumens(out.scene, overrides);
  for (const auto& [name, o] : overrides)
    if (!o.used) warnings.push_back({o.where, "material '" + name + "' is defined but no face uses it"});
  read_lights(root, path, warnings, out.scene);
  read_grids(root, path, warnings, out.scene);
  read_cameras(root, path, warnings, out.scene);
  // No [[cameras]]: the mesh files' own (glTF), else one framed.
  if (out.scene.cameras.empty())
    for (const auto& [spec, mesh] : meshes)
      for (Camera c : mesh.cameras) {
        c.eye = spec.scale * c.eye, c.look_at = spec.scale * c.look_at;
        out.scene.cameras.push_back(c);
      }
  const bool gltf = std::any_of(meshes.begin(), meshes.end(), [](const auto& m) { return is_gltf(m.first.file); });
  if (out.scene.cameras.empty())
    out.scene.cameras.push_back(frame_camera(out.scene, gltf ? Framing::GltfFront : Framing::MinusZ));
  if (const toml::node* n = root.get("solver")) out.scene.solver_defaults = raw_table(*n, path, "[solver]");
  if (const toml::node* n = root.get("render")) out.scene.render_defaults = raw_table(*n, path, "[render]");
  return out;
}

}  // namespace

LoadedScene load_scene(const std::string& path) {
  if (detail::extension(path) == ".toml") return load_scene_file(path);
  MeshSpec spec;
  spec.file = path;
  spec.where = {path, 0};
  std::map<std::string, Override> none;
  LoadedScene out;
  std::vector<std::pair<MeshSpec, MeshData>> meshes;
  meshes.emplace_back(spec, read_mesh(path));
  out.warnings = std::move(meshes.back().second.warnings);
  out.scene = assemble(path, meshes, out.warnings, none);
  out.scene.cameras = meshes.back().second.cameras;
  if (out.scene.cameras.empty())
    out.scene.cameras.push_back(frame_camera(out.scene, is_gltf(path) ? Framing::GltfFront : Framing::MinusZ));
  return out;
}

}  // namespace qmcrad::scene
