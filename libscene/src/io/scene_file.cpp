// The TOML scene file and the assembly of meshes into one Scene. The keys are a contract
// (README.md, "Scene files"); unknown keys are reported as warnings, which catches typos.

#include <toml++/toml.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <memory>
#include <map>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>

#include "qmcrad/scene/import.hpp"
#include "qmcrad/scene/photometric.hpp"
#include "qmcrad/scene/photometry.hpp"
#include "../text.hpp"

namespace qmcrad::scene {

using detail::invalid;
using detail::unreadable;

namespace {

bool is_gltf(const std::string& file) {
  const std::string e = detail::extension(file);
  return e == ".gltf" || e == ".glb";
}

struct MeshSpec {
  std::string file;
  std::string material;  // default for faces naming none ("" = built-in default)
  double scale = 1.0;
  std::optional<bool> two_sided;  ///< unset: the file's own (glTF doubleSided), else all or none
  bool colors = false;
  Location where;
};

struct Override {
  Material material;
  Location where;
  bool used = false;
  /// A light given photometrically: its total luminous flux (lm) or its luminance
  /// (cd/m^2); the emission's colour (Y normalised to 1) then says only its hue.
  std::optional<double> lumens, luminance;
};

Location at(const std::string& path, const toml::node& node) {
  return {path, static_cast<std::size_t>(node.source().begin.line)};
}

void warn_unknown(const toml::table& t, std::initializer_list<std::string_view> known, const std::string& path,
                  const std::string& context, Diagnostics& warnings) {
  for (auto&& [key, value] : t) {
    if (std::find(known.begin(), known.end(), key.str()) == known.end())
      warnings.push_back({at(path, value), "unknown key '" + std::string(key.str()) + "' in " + context + " (ignored)"});
  }
}

double number(const toml::node& n, const std::string& path, const std::string& what) {
  if (auto v = n.value<double>(); v && n.is_number()) {
    if (!std::isfinite(*v)) throw invalid(at(path, n), what + " is not finite");
    return *v;
  }
  throw invalid(at(path, n), what + " must be a number");
}

Vec3 vec3(const toml::node& n, const std::string& path, const std::string& what) {
  const toml::array* a = n.as_array();
  if (!a || a->size() != 3) throw invalid(at(path, n), what + " must be an array of 3 numbers");
  return {number(*a->get(0), path, what), number(*a->get(1), path, what), number(*a->get(2), path, what)};
}

Color color(const toml::node& n, const std::string& path, const std::string& what) {
  if (n.is_number()) {
    const double v = number(n, path, what);
    return {v, v, v};
  }
  const Vec3 v = vec3(n, path, what);
  return {v.x, v.y, v.z};
}

std::string text(const toml::node& n, const std::string& path, const std::string& what) {
  if (auto v = n.value<std::string>(); v && n.is_string()) return *v;
  throw invalid(at(path, n), what + " must be a string");
}

bool boolean(const toml::node& n, const std::string& path, const std::string& what) {
  if (auto v = n.value<bool>(); v && n.is_boolean()) return *v;
  throw invalid(at(path, n), what + " must be true or false");
}

std::uint32_t pixels(const toml::node& n, const std::string& path, const std::string& what) {
  const auto v = n.value<std::int64_t>();
  if (!n.is_integer() || !v || *v < 1 || *v > 65536) throw invalid(at(path, n), what + " must be an integer in 1..65536");
  return static_cast<std::uint32_t>(*v);
}

const toml::table& table(const toml::node& n, const std::string& path, const std::string& what) {
  if (const toml::table* t = n.as_table()) return *t;
  throw invalid(at(path, n), what + " must be a table");
}

std::map<std::string, std::string> raw_table(const toml::node& n, const std::string& path, const std::string& what) {
  std::map<std::string, std::string> out;
  for (auto&& [key, value] : table(n, path, what)) {
    if (auto s = value.value<std::string>(); s && value.is_string()) {
      out[std::string(key.str())] = *s;
    } else {
      std::ostringstream os;
      value.visit([&os](auto&& v) { os << v; });
      out[std::string(key.str())] = os.str();
    }
  }
  return out;
}

// A mesh file's own lights (glTF), scaled with it; a name another mesh's light has gets
// the mesh's index.
void append_lights(Scene& scene, const MeshSpec& spec, const MeshData& mesh, std::size_t mesh_index) {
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
void append_texcoords(Scene& scene, const MeshData& mesh) {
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

// Merges the meshes into one scene, resolving each face's material: a scene-file
// definition of its name, else the mesh file's, else the mesh's default.
Scene assemble(const std::string& source, const std::vector<std::pair<MeshSpec, MeshData>>& meshes, Diagnostics& warnings,
               std::map<std::string, Override>& overrides) {
  Scene scene;
  scene.source = source;
  std::map<std::pair<std::string, std::string>, std::uint32_t> index;  // (name, values) -> material
  auto add = [&](const Material& m) {
    auto [it, inserted] = index.try_emplace({m.name, material_key(m)}, static_cast<std::uint32_t>(scene.materials.size()));
    if (inserted) scene.materials.push_back(m);
    return it->second;
  };
  const bool any_normals =
      std::any_of(meshes.begin(), meshes.end(), [](const auto& m) { return !m.second.corner_normals.empty(); });
  std::map<std::string, std::uint32_t> surface_index;  // surface name -> index into scene.surface_names
  for (std::size_t mesh_index = 0; mesh_index < meshes.size(); ++mesh_index) {
    const auto& [spec, mesh] = meshes[mesh_index];
    // The mesh's textures join the scene's; its materials' maps are renumbered with them.
    const auto first_texture = static_cast<std::uint32_t>(scene.textures.size());
    scene.textures.insert(scene.textures.end(), mesh.textures.begin(), mesh.textures.end());
    auto with_textures = [&](const Material& m) { return renumbered(m, first_texture); };
    Material fallback = default_material();
    if (!spec.material.empty()) {
      auto o = overrides.find(spec.material);
      if (o != overrides.end()) {
        fallback = o->second.material;
        o->second.used = true;
      } else {
        bool found = false;
        for (std::size_t k = 0; k < mesh.materials.size(); ++k)
          if (mesh.material_defined[k] && mesh.materials[k].name == spec.material) {
            fallback = with_textures(mesh.materials[k]);
            found = true;
          }
        if (!found)
          throw invalid(spec.where,
                        "material '" + spec.material + "' is defined neither in the scene file nor in '" + spec.file + "'");
      }
    }
    // Only the materials some triangle uses enter the scene.
    std::vector<std::uint8_t> used(mesh.materials.size(), 0);
    for (std::uint32_t m : mesh.triangle_material) used[m] = 1;
    std::vector<std::uint32_t> resolved(mesh.materials.size(), 0);
    for (std::size_t k = 0; k < mesh.materials.size(); ++k) {
      if (!used[k]) continue;
      const Material& m = mesh.materials[k];
      auto o = m.name.empty() ? overrides.end() : overrides.find(m.name);
      if (o != overrides.end()) {
        resolved[k] = add(o->second.material);
        o->second.used = true;
      } else if (mesh.material_defined[k]) {
        resolved[k] = add(with_textures(m));
      } else {
        resolved[k] = add(fallback);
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
    const auto base = static_cast<std::uint32_t>(scene.vertices.size());
    // Corner normals for every triangle as soon as one mesh has them (zero: none).
    if (any_normals) {
      if (mesh.corner_normals.empty())
        scene.corner_normals.resize(scene.triangles.size() + mesh.triangles.size());
      else
        scene.corner_normals.insert(scene.corner_normals.end(), mesh.corner_normals.begin(), mesh.corner_normals.end());
    }
    append_texcoords(scene, mesh);
    for (const Vec3& v : mesh.vertices) scene.vertices.push_back(spec.scale * v);
    // Surfaces: the file's groups; a triangle in none belongs to the file's own name.
    std::vector<std::uint32_t> surface(mesh.groups.size() + 1);
    auto surface_of = [&](const std::string& name) {
      const auto [it, fresh] = surface_index.emplace(name, static_cast<std::uint32_t>(scene.surface_names.size()));
      if (fresh) scene.surface_names.push_back(name);
      return it->second;
    };
    for (std::size_t g = 0; g < mesh.groups.size(); ++g) surface[g] = surface_of(mesh.groups[g]);
    const std::string file = spec.file.substr(spec.file.find_last_of('/') + 1);
    bool ungrouped = mesh.groups.empty();
    for (std::uint32_t g : mesh.triangle_group) ungrouped = ungrouped || g >= mesh.groups.size();
    if (ungrouped) surface[mesh.groups.size()] = surface_of(file.substr(0, file.find_last_of('.')));
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      const auto& tri = mesh.triangles[t];
      scene.triangles.push_back({tri[0] + base, tri[1] + base, tri[2] + base});
      scene.triangle_material.push_back(resolved[mesh.triangle_material[t]]);
      const std::uint32_t g = mesh.triangle_group.empty() ? 0xFFFFFFFFu : mesh.triangle_group[t];
      scene.triangle_surface.push_back(surface[g < mesh.groups.size() ? g : mesh.groups.size()]);
      const bool from_file = !mesh.triangle_two_sided.empty() && mesh.triangle_two_sided[t];
      scene.two_sided.push_back(spec.two_sided.value_or(from_file) ? 1 : 0);
    }
    append_lights(scene, spec, mesh, mesh_index);
  }
  scene.finalize();
  return scene;
}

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

// [materials.NAME]: definitions and overrides by name, each checked where its line is known.
std::map<std::string, Override> read_materials(const toml::table& root, const std::string& path, Diagnostics& warnings) {
  std::map<std::string, Override> overrides;
  if (const toml::node* mats = root.get("materials")) {
    for (auto&& [key, node] : table(*mats, path, "[materials]")) {
      const std::string name(key.str());
      const toml::table& t = table(node, path, "material '" + name + "'");
      warn_unknown(t, {"reflectance", "emission", "mirror", "lumens", "luminance"}, path, "material '" + name + "'", warnings);
      Override o;
      o.where = at(path, node);
      o.material.name = name;
      if (const toml::node* n = t.get("mirror"))
        o.material.kind = boolean(*n, path, "mirror") ? MaterialKind::Mirror : MaterialKind::Diffuse;
      if (o.material.is_mirror()) o.material.reflectance = {1, 1, 1};
      if (const toml::node* n = t.get("reflectance")) o.material.reflectance = color(*n, path, "reflectance");
      if (const toml::node* n = t.get("emission")) o.material.emission = color(*n, path, "emission");
      // Photometric lights (docs/PHOTOMETRY.md's convention): lumens over the material's
      // emitting area, or cd/m^2; the emission, when given, is the colour (white if not).
      const toml::node* lm = t.get("lumens");
      const toml::node* cd = t.get("luminance");
      if (lm && cd)
        throw invalid(at(path, *cd), "material '" + name + "' gives both lumens and luminance: one says the light's strength");
      if (lm || cd) {
        const toml::node& n = lm ? *lm : *cd;
        const double v = number(n, path, lm ? "lumens" : "luminance");
        if (lm ? !(v > 0) : !(v >= 0))
          throw invalid(at(path, n), std::string(lm ? "lumens" : "luminance") + " " + std::to_string(v) +
                                         (lm ? " must be positive" : " must be >= 0"));
        if (o.material.is_mirror()) throw invalid(at(path, n), "material '" + name + "' is a mirror: mirrors do not emit");
        if (!t.get("emission")) o.material.emission = {1, 1, 1};
        if (!(luma(o.material.emission) > 0))
          throw invalid(at(path, n), "material '" + name + "': its emission colour has no luminance to scale to the " +
                                         (lm ? "lumens" : "luminance") + " (give e.g. emission = [1, 0.9, 0.8])");
        // The colour with Y = 1: the strength is set from it once the area is known.
        o.material.emission = (1 / luma(o.material.emission)) * o.material.emission;
        if (lm)
          o.lumens = v;
        else
          o.luminance = v;
        if (cd) o.material.emission = (v / kLuminousEfficacy) * o.material.emission;
      }
      // Check values here, where the line is known.
      Scene probe;
      probe.source = o.where.str();
      try {
        probe.materials = {o.material};
        probe.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
        probe.triangles = {{0, 1, 2}};
        probe.triangle_material = {0};
        probe.finalize();
      } catch (const SceneError& e) {
        throw invalid(o.where, std::string(e.what()).substr(probe.source.size() + 2));
      }
      overrides[name] = o;
    }
  }

  return overrides;
}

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

// [[cameras]], each validated, names distinct.
void read_cameras(const toml::table& root, const std::string& path, Diagnostics& warnings, Scene& scene) {
  if (const toml::node* cams = root.get("cameras")) {
    const toml::array* list = cams->as_array();
    if (!list) throw invalid(at(path, *cams), "cameras must be an array of tables ([[cameras]])");
    std::set<std::string> names;
    for (const toml::node& node : *list) {
      const toml::table& t = table(node, path, "[[cameras]]");
      warn_unknown(t, {"name", "eye", "look_at", "up", "fov_y", "width", "height"}, path, "[[cameras]]", warnings);
      Camera c;
      const Location where = at(path, node);
      c.name = "camera" + std::to_string(scene.cameras.size());
      if (const toml::node* n = t.get("name")) c.name = text(*n, path, "name");
      const toml::node* eye = t.get("eye");
      const toml::node* look = t.get("look_at");
      if (!eye || !look) throw invalid(where, "camera '" + c.name + "' needs eye and look_at");
      c.eye = vec3(*eye, path, "eye");
      c.look_at = vec3(*look, path, "look_at");
      if (const toml::node* n = t.get("up")) c.up = vec3(*n, path, "up");
      if (const toml::node* n = t.get("fov_y")) c.fov_y = number(*n, path, "fov_y");
      if (const toml::node* n = t.get("width")) c.width = pixels(*n, path, "width");
      if (const toml::node* n = t.get("height")) c.height = pixels(*n, path, "height");
      validate_camera(c, where);
      if (!names.insert(c.name).second) throw invalid(where, "a second camera named '" + c.name + "'");
      scene.cameras.push_back(c);
    }
  }
}

// The hue of a light's colour (Y = 1), for photometric strengths; white without one.
Color light_hue(const toml::table& t, const std::string& path, const std::string& who) {
  if (const toml::node* n = t.get("color")) {
    const Color c = color(*n, path, "color");
    if (!(c.r >= 0 && c.g >= 0 && c.b >= 0) || !(luma(c) > 0))
      throw invalid(at(path, *n), who + ": its color must be >= 0 in every channel with a luminance (Y) above 0");
    return (1 / luma(c)) * c;
  }
  return {1, 1, 1};
}

// A light's strength key: present, a number, positive (zero: a light that gives nothing).
std::optional<double> strength(const toml::table& t, const char* key, const std::string& path, const std::string& who) {
  const toml::node* n = t.get(key);
  if (!n) return std::nullopt;
  const double v = number(*n, path, key);
  if (!(v >= 0)) throw invalid(at(path, *n), who + ": " + key + " " + std::to_string(v) + " must be >= 0");
  return v;
}

double cone_angle(const toml::table& t, const char* key, double fallback, const std::string& path) {
  const toml::node* n = t.get(key);
  return n ? number(*n, path, key) * std::numbers::pi / 180 : fallback;
}

// What read_light's steps share of one [[lights]] table.
struct LightTable {
  const toml::table& t;
  const std::string& path;
  Location where;
  std::string who;  // "spot light 'name'", for messages
  Color hue;
  const toml::node* get(const char* key) const { return t.get(key); }
  Location at_key(const char* key) const { return at(path, *t.get(key)); }
};

// A directional light: its direction and illuminance (lx).
void read_directional(const LightTable& lt, Light& l, Diagnostics& warnings) {
  if (!lt.get("direction")) throw invalid(lt.where, lt.who + " needs a direction (where its light travels)");
  for (const char* key : {"intensity", "lumens", "ies"})
    if (lt.get(key))
      throw invalid(lt.at_key(key), lt.who + ": a directional light is given by its illuminance (lx), not by " + key);
  const std::optional<double> lx = strength(lt.t, "illuminance", lt.path, lt.who);
  if (!lx) throw invalid(lt.where, lt.who + " needs an illuminance (lx on a plane facing it)");
  if (lt.get("position")) warnings.push_back({lt.at_key("position"), lt.who + ": a directional light has no position (ignored)"});
  l.direction = vec3(*lt.get("direction"), lt.path, "direction");
  l.irradiance = (*lx / kLuminousEfficacy) * lt.hue;
}

// A point or spot light: its position, a spot's axis and cones, intensity (cd) or lumens
// (set once the cones are checked: read_light).
void read_positioned(const LightTable& lt, Light& l, Diagnostics& warnings) {
  if (l.kind == Light::Kind::Spot) {
    if (!lt.get("direction")) throw invalid(lt.where, lt.who + " needs a direction (its axis)");
    l.direction = vec3(*lt.get("direction"), lt.path, "direction");
    l.outer_cone = cone_angle(lt.t, "outer_cone", l.outer_cone, lt.path);
    l.inner_cone = cone_angle(lt.t, "inner_cone", 0.0, lt.path);
  } else {
    if (lt.get("direction"))
      warnings.push_back({lt.at_key("direction"), lt.who + ": a point light shines every way; its direction is ignored"});
    for (const char* key : {"inner_cone", "outer_cone"})
      if (lt.get(key)) warnings.push_back({lt.at_key(key), lt.who + ": a point light has no cone; " + key + " is ignored"});
  }
  const std::optional<double> cd = strength(lt.t, "intensity", lt.path, lt.who);
  if (cd && lt.get("lumens"))
    throw invalid(lt.at_key("lumens"), lt.who + " gives both intensity and lumens: one says its strength");
  if (!cd && !lt.get("lumens")) throw invalid(lt.where, lt.who + " needs an intensity (cd) or lumens");
  l.intensity = ((cd ? *cd : 0.0) / kLuminousEfficacy) * lt.hue;
}

// A luminaire of a photometric file (relative to the scene file): its nadir (direction)
// and C = 0 half-plane (c0: +x, or +z when the direction lies along x); the file's candela
// as they are, or scaled to lumens (read_light). Files read once per scene file.
void read_goniometric(const LightTable& lt, Light& l, std::map<std::string, std::shared_ptr<const PhotometricTable>>& files) {
  if (!lt.get("direction")) throw invalid(lt.where, lt.who + " needs a direction (its nadir: gamma = 0)");
  if (lt.get("intensity"))
    throw invalid(lt.at_key("intensity"), lt.who + ": a photometric file's candela are its intensity (scale them with lumens)");
  for (const char* key : {"inner_cone", "outer_cone"})
    if (lt.get(key)) throw invalid(lt.at_key(key), lt.who + ": a photometric file has no cones (" + key + ")");
  l.direction = vec3(*lt.get("direction"), lt.path, "direction");
  if (lt.get("c0")) {
    l.c0 = vec3(*lt.get("c0"), lt.path, "c0");
  } else {
    const double len = length(l.direction);
    l.c0 = len > 0 && std::abs(l.direction.x) > 0.99 * len ? Vec3{0, 0, 1} : Vec3{1, 0, 0};
  }
  const std::string name = text(*lt.get("ies"), lt.path, "ies");
  const std::string file = name.empty() || name[0] == '/' ? name : detail::join_path(detail::directory_of(lt.path), name);
  auto [it, fresh] = files.try_emplace(file);
  if (fresh) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec))
      throw unreadable(lt.at_key("ies"), lt.who + ": the photometric file '" + file + "' does not exist or is not a file");
    it->second = std::make_shared<const PhotometricTable>(read_photometric(file));
  }
  l.table = it->second;
  if (!(l.table->flux > 0)) throw invalid(lt.at_key("ies"), lt.who + ": the photometric file '" + file + "' sends no light");
  l.intensity = (1 / kLuminousEfficacy) * lt.hue;
}

// One [[lights]] table: its kind, place and strength in the scene file's units (cd, lm,
// lx), converted to W through the colour's Y at 179 lm/W (docs/PHOTOMETRY.md). A light
// with ies is goniometric.
Light read_light(const toml::table& t, std::size_t k, const std::string& path, Diagnostics& warnings,
                 std::map<std::string, std::shared_ptr<const PhotometricTable>>& files) {
  warn_unknown(t,
               {"type", "name", "position", "direction", "intensity", "lumens", "illuminance", "color", "inner_cone",
                "outer_cone", "ies", "c0"},
               path, "[[lights]]", warnings);
  Light l;
  l.name = "light" + std::to_string(k);
  if (const toml::node* n = t.get("name")) l.name = text(*n, path, "name");
  LightTable lt{t, path, at(path, t), "light '" + l.name + "'", {}};
  const toml::node* type = t.get("type");
  if (!type && !t.get("ies")) throw invalid(lt.where, lt.who + " needs a type: point, spot or directional (or an ies file)");
  const std::string kind = type ? text(*type, path, "type") : "goniometric";
  if (kind == "point")
    l.kind = Light::Kind::Point;
  else if (kind == "spot")
    l.kind = Light::Kind::Spot;
  else if (kind == "directional")
    l.kind = Light::Kind::Directional;
  else if (kind == "goniometric" && t.get("ies"))
    l.kind = Light::Kind::Goniometric;
  else
    throw invalid(at(path, *type),
                  lt.who + ": unknown type '" + kind + "' (point, spot or directional; a light with ies is goniometric)");
  if (t.get("ies") && l.kind != Light::Kind::Goniometric && l.kind != Light::Kind::Directional)
    throw invalid(lt.at_key("ies"), lt.who + ": a light with ies is goniometric: leave out its type '" + kind + "'");
  lt.who = std::string(light_kind_name(l.kind)) + " " + lt.who;
  lt.hue = light_hue(t, path, lt.who);
  if (l.kind != Light::Kind::Directional) {
    if (!t.get("position")) throw invalid(lt.where, lt.who + " needs a position");
    l.position = vec3(*t.get("position"), path, "position");
    if (t.get("illuminance"))
      throw invalid(lt.at_key("illuminance"), lt.who + ": illuminance gives a directional light; give intensity or lumens");
  }
  if (l.kind == Light::Kind::Directional)
    read_directional(lt, l, warnings);
  else if (l.kind == Light::Kind::Goniometric)
    read_goniometric(lt, l, files);
  else
    read_positioned(lt, l, warnings);
  // Check values here, where the line is known (the lumens need a valid cone first).
  Scene probe;
  probe.source = lt.where.str();
  try {
    probe.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    probe.triangles = {{0, 1, 2}};
    probe.triangle_material = {0};
    probe.materials = {Material{}};
    probe.light_sources = {l};
    probe.finalize();
  } catch (const SceneError& e) {
    throw invalid(lt.where, std::string(e.what()).substr(probe.source.size() + 2));
  }
  l = probe.light_sources[0];
  if (const std::optional<double> lm = strength(t, "lumens", path, lt.who); lm && l.kind != Light::Kind::Directional)
    l.intensity = (*lm / (kLuminousEfficacy * intensity_solid_angle(l))) * lt.hue;
  return l;
}

// [sky]: a light source named "sky" of a type (uniform, overcast), its illuminance on an
// unobstructed horizontal plane (lx), a colour and the zenith (up, default +y).
void read_sky(const toml::table& root, const std::string& path, Diagnostics& warnings, Scene& scene) {
  const toml::node* node = root.get("sky");
  if (!node) return;
  const toml::table& t = table(*node, path, "[sky]");
  warn_unknown(t, {"type", "illuminance", "color", "up"}, path, "[sky]", warnings);
  const Location where = at(path, *node);
  Light l;
  l.kind = Light::Kind::Sky;
  l.name = "sky";
  const std::string type = t.get("type") ? text(*t.get("type"), path, "type") : "uniform";
  if (type == "uniform")
    l.sky_model = Light::SkyModel::Uniform;
  else if (type == "overcast")
    l.sky_model = Light::SkyModel::Overcast;
  else
    throw invalid(at(path, *t.get("type")), "[sky]: unknown type '" + type + "' (uniform or overcast)");
  const std::optional<double> lx = strength(t, "illuminance", path, "[sky]");
  if (!lx) throw invalid(where, "[sky] needs an illuminance (lx on an unobstructed horizontal plane)");
  l.irradiance = (*lx / kLuminousEfficacy) * light_hue(t, path, "[sky]");
  l.direction = t.get("up") ? vec3(*t.get("up"), path, "up") : Vec3{0, 1, 0};
  if (!(length(l.direction) > 0)) throw invalid(at(path, *t.get("up")), "[sky]: up is the zero vector");
  for (const Light& other : scene.light_sources)
    if (other.name == "sky") throw invalid(where, "[sky]: a light is already named 'sky'");
  scene.light_sources.push_back(l);
}

// [[lights]], names distinct.
void read_lights(const toml::table& root, const std::string& path, Diagnostics& warnings, Scene& scene) {
  read_sky(root, path, warnings, scene);
  const toml::node* lights = root.get("lights");
  if (!lights) {
    scene.finalize();
    return;
  }
  const toml::array* list = lights->as_array();
  if (!list) throw invalid(at(path, *lights), "lights must be an array of tables ([[lights]])");
  std::set<std::string> names;
  for (const Light& l : scene.light_sources) names.insert(l.name);
  std::map<std::string, std::shared_ptr<const PhotometricTable>> files;
  for (const toml::node& node : *list) {
    Light l = read_light(table(node, path, "[[lights]]"), scene.light_sources.size(), path, warnings, files);
    if (!names.insert(l.name).second) throw invalid(at(path, node), "a second light named '" + l.name + "'");
    scene.light_sources.push_back(std::move(l));
  }
  scene.finalize();
}

// A grid over a named planar surface: the plane's rectangle that bounds the surface, axes
// along the world's x (or z for a plane across x) projected into it, raised by height along
// the surface's normal, its points kept over the surface's triangles; band 0.5 m.
void grid_over_surface(const Scene& scene, const std::string& surface, Grid& g, const Location& where) {
  const auto named = std::find(scene.surface_names.begin(), scene.surface_names.end(), surface);
  if (named == scene.surface_names.end())
    throw invalid(where, "grid '" + g.name + "': no surface named '" + surface + "' (the mesh files' groups and nodes)");
  const auto k = static_cast<std::uint32_t>(named - scene.surface_names.begin());
  Vec3 n{};
  for (std::uint32_t t = 0; t < scene.triangle_count(); ++t)
    if (scene.triangle_surface[t] == k && scene.area[t] > 0) {
      if (g.over.empty()) n = scene.normal[t];
      if (dot(scene.normal[t], n) < 1 - 1e-6)
        throw invalid(where, "grid '" + g.name + "': surface '" + surface + "' is not planar (give a rectangle: corner, u, v)");
      g.over.push_back(t);
    }
  if (g.over.empty()) throw invalid(where, "grid '" + g.name + "': surface '" + surface + "' has no area");
  const Vec3 axis = std::abs(n.x) > 0.9 ? Vec3{0, 0, 1} : Vec3{1, 0, 0};
  const Vec3 eu = (1 / length(axis - dot(axis, n) * n)) * (axis - dot(axis, n) * n), ev = cross(n, eu);
  double lo_u = HUGE_VAL, hi_u = -HUGE_VAL, lo_v = HUGE_VAL, hi_v = -HUGE_VAL;
  const Vec3 origin = scene.vertex(g.over[0], 0);
  for (const std::uint32_t t : g.over)
    for (int c = 0; c < 3; ++c) {
      const Vec3 d = scene.vertex(t, c) - origin;
      lo_u = std::min(lo_u, dot(d, eu)), hi_u = std::max(hi_u, dot(d, eu));
      lo_v = std::min(lo_v, dot(d, ev)), hi_v = std::max(hi_v, dot(d, ev));
    }
  g.corner = origin + lo_u * eu + lo_v * ev;
  g.u = (hi_u - lo_u) * eu;
  g.v = (hi_v - lo_v) * ev;
}

// [[grids]]: over a surface (surface, height) or a rectangle (corner, u, v: measured on
// the side of cross(u, v)); spacing (default EN 12464-1's) and band (default 0.5 m over a
// surface, 0 for a rectangle).
void read_grids(const toml::table& root, const std::string& path, Diagnostics& warnings, Scene& scene) {
  const toml::node* grids = root.get("grids");
  if (!grids) return;
  const toml::array* list = grids->as_array();
  if (!list) throw invalid(at(path, *grids), "grids must be an array of tables ([[grids]])");
  std::set<std::string> names;
  for (const toml::node& node : *list) {
    const toml::table& t = table(node, path, "[[grids]]");
    warn_unknown(t, {"name", "surface", "height", "corner", "u", "v", "spacing", "band"}, path, "[[grids]]", warnings);
    const Location where = at(path, node);
    Grid g;
    g.name = t.get("name") ? text(*t.get("name"), path, "name") : "grid" + std::to_string(scene.grids.size());
    g.where = where.str();
    const bool on_surface = t.get("surface") != nullptr;
    if (on_surface == (t.get("corner") || t.get("u") || t.get("v")))
      throw invalid(where, "grid '" + g.name + "' needs either a surface or a rectangle (corner, u, v), not both");
    const double height = t.get("height") ? number(*t.get("height"), path, "height") : 0.0;
    g.band = t.get("band") ? number(*t.get("band"), path, "band") : (on_surface ? 0.5 : 0.0);
    g.spacing = t.get("spacing") ? number(*t.get("spacing"), path, "spacing") : 0.0;
    if (g.band < 0) throw invalid(at(path, *t.get("band")), "grid '" + g.name + "': band must be >= 0");
    if (t.get("spacing") && !(g.spacing > 0))
      throw invalid(at(path, *t.get("spacing")), "grid '" + g.name + "': spacing must be > 0");
    if (on_surface) {
      grid_over_surface(scene, text(*t.get("surface"), path, "surface"), g, where);
      const Vec3 n = (1 / length(cross(g.u, g.v))) * cross(g.u, g.v);
      g.corner = g.corner + height * n;
    } else {
      if (!t.get("corner") || !t.get("u") || !t.get("v")) throw invalid(where, "grid '" + g.name + "' needs corner, u and v");
      g.corner = vec3(*t.get("corner"), path, "corner");
      g.u = vec3(*t.get("u"), path, "u");
      g.v = vec3(*t.get("v"), path, "v");
      const double len = length(cross(g.u, g.v));
      if (!(len > 0)) throw invalid(where, "grid '" + g.name + "': u and v must span a plane");
      g.corner = g.corner + (height / len) * cross(g.u, g.v);
    }
    (void)grid_cells(g);  // a band that leaves nothing, or too many cells, fail here with the line
    if (!names.insert(g.name).second) throw invalid(where, "a second grid named '" + g.name + "'");
    scene.grids.push_back(std::move(g));
  }
}

// Lights given in lumens: each light (a connected patch of the material's faces: they
// share a vertex position) gets the radiance that gives that flux over its emitting area
// (both sides of two-sided faces): Phi = 179 lm/W x pi x L_Y x area. Lights of other areas
// get copies of the material (same name) with their own radiance.
void set_lumens(Scene& scene, const std::map<std::string, Override>& overrides) {
  bool changed = false;
  for (const auto& [name, o] : overrides) {
    if (!o.lumens) continue;
    const std::size_t materials = scene.materials.size();
    for (std::size_t k = 0; k < materials; ++k) {
      if (scene.materials[k].name != name) continue;
      std::vector<std::uint32_t> tris;
      for (std::uint32_t t = 0; t < scene.triangle_count(); ++t)
        if (scene.triangle_material[t] == k) tris.push_back(t);
      if (tris.empty()) continue;  // no face uses it: the caller warns
      // Union-find over the triangles, joined through shared vertex positions.
      std::vector<std::uint32_t> parent(tris.size());
      for (std::uint32_t i = 0; i < parent.size(); ++i) parent[i] = i;
      auto find = [&](std::uint32_t i) {
        while (parent[i] != i) i = parent[i] = parent[parent[i]];
        return i;
      };
      std::map<std::array<double, 3>, std::uint32_t> first;
      for (std::uint32_t i = 0; i < tris.size(); ++i)
        for (int c = 0; c < 3; ++c) {
          const Vec3 p = scene.vertex(tris[i], c);
          const auto [it, fresh] = first.emplace(std::array<double, 3>{p.x, p.y, p.z}, i);
          if (!fresh) parent[find(i)] = find(it->second);
        }
      std::map<std::uint32_t, double> area;  // per light (its root): emitting area
      for (std::uint32_t i = 0; i < tris.size(); ++i) area[find(i)] += scene.area[tris[i]] * (scene.two_sided[tris[i]] ? 2 : 1);
      const Color colour = scene.materials[k].emission;  // Y = 1 (read_materials)
      std::map<double, std::uint32_t> by_area;           // lights of one area share one material
      for (const auto& [root, a] : area) {
        if (!(a > 0)) continue;
        if (by_area.empty()) {
          by_area[a] = static_cast<std::uint32_t>(k);
          scene.materials[k].emission = (*o.lumens / (kLuminousEfficacy * std::numbers::pi * a)) * colour;
        } else if (!by_area.count(a)) {
          Material m = scene.materials[k];
          m.emission = (*o.lumens / (kLuminousEfficacy * std::numbers::pi * a)) * colour;
          by_area[a] = static_cast<std::uint32_t>(scene.materials.size());
          scene.materials.push_back(m);
        }
      }
      for (std::uint32_t i = 0; i < tris.size(); ++i) {
        const auto it = by_area.find(area[find(i)]);
        if (it != by_area.end()) scene.triangle_material[tris[i]] = it->second;
      }
      changed = true;
    }
  }
  if (changed) scene.finalize();
}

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
