// The assembly of a scene's meshes into one Scene (internal; tables.hpp): their materials
// resolved against the scene file's definitions, their textures, geometry, surfaces and
// lights appended.

#include <algorithm>
#include <map>
#include <optional>
#include <sstream>

#include "tables.hpp"

namespace qmcrad::scene::detail {

namespace {

// A mesh file's own lights (glTF), scaled with it; a name another mesh's light has gets
// the mesh's index.
void append_lights(SceneDescription& scene, const MeshSpec& spec, const MeshData& mesh, std::size_t mesh_index) {
  for (Light l : mesh.lights) {
    l.position = spec.scale * l.position;
    for (const Light& other : scene.light_sources)
      if (other.name == l.name) l.name += "-" + std::to_string(mesh_index);
    scene.light_sources.push_back(std::move(l));
  }
}

// What makes two materials of one name the same material: every value, as text.
std::string material_key(const Material& m) {
  std::ostringstream key;
  key.precision(17);
  key << m.reflectance.r << ' ' << m.reflectance.g << ' ' << m.reflectance.b << ' ' << m.emission.r << ' ' << m.emission.g << ' '
      << m.emission.b << ' ' << static_cast<int>(m.kind);
  if (m.mask) key << " mask " << m.opacity << ' ' << m.alpha_cutoff << ' ' << int{m.opacity_channel};
  for (const std::optional<TextureMap>& map : {m.reflectance_map, m.emission_map, m.opacity_map}) {
    key << " |";
    if (!map) continue;
    key << ' ' << map->texture << ' ' << map->texcoord;
    for (double a : map->transform) key << ' ' << a;
  }
  return key.str();
}

// A mesh's material with its texture maps' indices moved by first (where the mesh's
// textures start among the scene's).
Material renumbered(Material m, std::uint32_t first) {
  for (std::optional<TextureMap>* map : {&m.reflectance_map, &m.emission_map, &m.opacity_map})
    if (*map) (*map)->texture += first;
  return m;
}

// The mesh's texture coordinates after the scene's triangles so far: every set the scene
// has covers every triangle (zero where a mesh lacks the set).
void append_texcoords(SceneDescription& scene, const MeshData& mesh) {
  const std::size_t before = scene.triangles.size(), n = mesh.triangles.size();
  if (mesh.texcoords.size() > scene.texcoords.size()) scene.texcoords.resize(mesh.texcoords.size());
  for (std::size_t k = 0; k < scene.texcoords.size(); ++k) {
    auto& set = scene.texcoords[k];
    set.resize(before);
    if (k < mesh.texcoords.size() && mesh.texcoords[k].size() == n)
      set.insert(set.end(), mesh.texcoords[k].begin(), mesh.texcoords[k].end());
    else
      set.resize(before + n);
  }
}

// The scene being assembled: its materials by (name, values), its surfaces by name.
class Assembly {
 public:
  Assembly(const std::string& source, bool any_normals) : any_normals_(any_normals) { scene_.source = source; }

  // Mesh number mesh_index: its textures, materials (resolved against the overrides),
  // geometry, surfaces and lights.
  void add(const MeshSpec& spec, const MeshData& mesh, std::size_t mesh_index, std::map<std::string, Override>& overrides,
           Diagnostics& warnings) {
    // The mesh's textures join the scene's; its materials' maps are renumbered with them.
    const auto first_texture = static_cast<std::uint32_t>(scene_.textures.size());
    scene_.textures.insert(scene_.textures.end(), mesh.textures.begin(), mesh.textures.end());
    const std::vector<std::uint32_t> resolved = resolve_materials(spec, mesh, first_texture, overrides, warnings);
    append_geometry(spec, mesh, resolved);
    append_lights(scene_, spec, mesh, mesh_index);
  }

  SceneDescription finish() { return std::move(scene_); }

 private:
  // Material m's index in the scene, added when no material of its name and values is there.
  std::uint32_t material(const Material& m) {
    auto [it, inserted] = index_.try_emplace({m.name, material_key(m)}, static_cast<std::uint32_t>(scene_.materials.size()));
    if (inserted) scene_.materials.push_back(m);
    return it->second;
  }

  // The material of the mesh's faces that name none defined: the mesh's material (a
  // scene-file definition, else the mesh file's), else the built-in default.
  static Material fallback(const MeshSpec& spec, const MeshData& mesh, std::uint32_t first_texture,
                           std::map<std::string, Override>& overrides) {
    if (spec.material.empty()) return default_material();
    auto o = overrides.find(spec.material);
    if (o != overrides.end()) {
      o->second.used = true;
      return o->second.material;
    }
    std::optional<Material> found;
    for (std::size_t k = 0; k < mesh.materials.size(); ++k)
      if (mesh.material_defined[k] && mesh.materials[k].name == spec.material)
        found = renumbered(mesh.materials[k], first_texture);
    if (!found)
      throw invalid(spec.where,
                    "material '" + spec.material + "' is defined neither in the scene file nor in '" + spec.file + "'");
    return *found;
  }

  // Per mesh material its scene material, for those some triangle uses: a scene-file
  // definition of its name, else the mesh file's, else the fallback (with a warning when
  // the face named one that is defined nowhere).
  std::vector<std::uint32_t> resolve_materials(const MeshSpec& spec, const MeshData& mesh, std::uint32_t first_texture,
                                               std::map<std::string, Override>& overrides, Diagnostics& warnings) {
    const Material otherwise = fallback(spec, mesh, first_texture, overrides);
    std::vector<std::uint8_t> used(mesh.materials.size(), 0);
    for (std::uint32_t m : mesh.triangle_material) used[m] = 1;
    std::vector<std::uint32_t> resolved(mesh.materials.size(), 0);
    for (std::size_t k = 0; k < mesh.materials.size(); ++k) {
      if (!used[k]) continue;  // only the materials some triangle uses enter the scene
      const Material& m = mesh.materials[k];
      auto o = m.name.empty() ? overrides.end() : overrides.find(m.name);
      if (o != overrides.end()) {
        resolved[k] = material(o->second.material);
        o->second.used = true;
      } else if (mesh.material_defined[k]) {
        resolved[k] = material(renumbered(m, first_texture));
      } else {
        resolved[k] = material(otherwise);
        if (!m.name.empty()) {
          const Location where = k < mesh.material_used_at.size() ? mesh.material_used_at[k] : Location{spec.file, 0};
          warnings.push_back({where, "material '" + m.name +
                                         "' is defined neither in a material library nor in a scene "
                                         "file; the " +
                                         (spec.material.empty() ? "default" : "mesh's material '" + spec.material + "'") +
                                         " is used"});
        }
      }
    }
    return resolved;
  }

  // The surface of that name's index, added when new.
  std::uint32_t surface(const std::string& name) {
    const auto [it, fresh] = surface_index_.emplace(name, static_cast<std::uint32_t>(scene_.surface_names.size()));
    if (fresh) scene_.surface_names.push_back(name);
    return it->second;
  }

  // The mesh's vertices (scaled), corner normals, texture coordinates and triangles with
  // their materials, surfaces (the file's groups; a triangle in none belongs to the file's
  // own name) and sidedness.
  void append_geometry(const MeshSpec& spec, const MeshData& mesh, const std::vector<std::uint32_t>& resolved) {
    const auto base = static_cast<std::uint32_t>(scene_.vertices.size());
    // Corner normals for every triangle as soon as one mesh has them (zero: none).
    if (any_normals_) {
      if (mesh.corner_normals.empty())
        scene_.corner_normals.resize(scene_.triangles.size() + mesh.triangles.size());
      else
        scene_.corner_normals.insert(scene_.corner_normals.end(), mesh.corner_normals.begin(), mesh.corner_normals.end());
    }
    append_texcoords(scene_, mesh);
    for (const Vec3& v : mesh.vertices) scene_.vertices.push_back(spec.scale * v);
    std::vector<std::uint32_t> surfaces(mesh.groups.size() + 1);
    for (std::size_t g = 0; g < mesh.groups.size(); ++g) surfaces[g] = surface(mesh.groups[g]);
    const std::string file = spec.file.substr(spec.file.find_last_of('/') + 1);
    bool ungrouped = mesh.groups.empty();
    for (std::uint32_t g : mesh.triangle_group) ungrouped = ungrouped || g >= mesh.groups.size();
    if (ungrouped) surfaces[mesh.groups.size()] = surface(file.substr(0, file.find_last_of('.')));
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      const auto& tri = mesh.triangles[t];
      scene_.triangles.push_back({tri[0] + base, tri[1] + base, tri[2] + base});
      scene_.triangle_material.push_back(resolved[mesh.triangle_material[t]]);
      const std::uint32_t g = mesh.triangle_group.empty() ? 0xFFFFFFFFu : mesh.triangle_group[t];
      scene_.triangle_surface.push_back(surfaces[g < mesh.groups.size() ? g : mesh.groups.size()]);
      const bool from_file = !mesh.triangle_two_sided.empty() && mesh.triangle_two_sided[t];
      scene_.two_sided.push_back(spec.two_sided.value_or(from_file) ? 1 : 0);
    }
  }

  SceneDescription scene_;
  bool any_normals_;
  std::map<std::pair<std::string, std::string>, std::uint32_t> index_;  // (name, values) -> material
  std::map<std::string, std::uint32_t> surface_index_;                  // surface name -> index into scene_.surface_names
};

}  // namespace

SceneDescription assemble(const std::string& source, const std::vector<std::pair<MeshSpec, MeshData>>& meshes,
                          Diagnostics& warnings, std::map<std::string, Override>& overrides) {
  const bool any_normals =
      std::any_of(meshes.begin(), meshes.end(), [](const auto& m) { return !m.second.corner_normals.empty(); });
  Assembly a(source, any_normals);
  for (std::size_t k = 0; k < meshes.size(); ++k) a.add(meshes[k].first, meshes[k].second, k, overrides, warnings);
  return a.finish();
}

bool is_gltf(const std::string& file) {
  const std::string e = extension(file);
  return e == ".gltf" || e == ".glb";
}

}  // namespace qmcrad::scene::detail
