// [[lights]] of a scene file (internal; tables.hpp): point, spot and directional lights and
// photometric luminaires, in the file's units (cd, lm, lx) converted to W through the
// colour's Y at 179 lm/W (docs/PHOTOMETRY.md).

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <numbers>
#include <set>

#include "qmcrad/scene/photometric.hpp"
#include "qmcrad/scene/photometry.hpp"

#include "tables.hpp"

namespace qmcrad::scene::detail {

namespace {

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

// A luminaire of a photometric file (relative to the scene file): its nadir (direction;
// types B and A: its aim) and C = 0 half-plane (c0: +x, or +z when the direction lies
// along x; types B and A: the measurement's up); the file's candela
// as they are, or scaled to lumens (read_light). Files read once per scene file.
void read_goniometric(const LightTable& lt, Light& l, std::map<std::string, std::shared_ptr<const PhotometricTable>>& files) {
  if (!lt.get("direction"))
    throw invalid(lt.where, lt.who + " needs a direction (its nadir, gamma = 0; for type B or A photometry its aim)");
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
                 std::map<std::string, std::shared_ptr<const PhotometricTable>>& files, const Vec3& up) {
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
  SceneDescription probe;
  probe.source = lt.where.str();
  probe.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  probe.triangles = {{0, 1, 2}};
  probe.triangle_material = {0};
  probe.materials = {Material{}};
  probe.light_sources = {l};
  try {
    l = Scene(probe).light_sources()[0];  // (its directions made unit vectors)
  } catch (const SceneError& e) {
    throw invalid(lt.where, std::string(e.what()).substr(probe.source.size() + 2));
  }
  if (const std::optional<double> lm = strength(t, "lumens", path, lt.who); lm && l.kind != Light::Kind::Directional)
    l.intensity = (*lm / (kLuminousEfficacy * intensity_solid_angle(l))) * lt.hue;
  // IES tilt data, by the tilt from the [site]'s up (or +y).
  l.intensity = tilt_factor(l, up) * l.intensity;
  return l;
}

}  // namespace

// [[lights]], names distinct.
void read_lights(const toml::table& root, const std::string& path, Diagnostics& warnings, SceneDescription& scene) {
  read_sky(root, path, warnings, scene);
  const toml::node* lights = root.get("lights");
  if (!lights) return;
  const toml::array* list = lights->as_array();
  if (!list) throw invalid(at(path, *lights), "lights must be an array of tables ([[lights]])");
  std::set<std::string> names;
  for (const Light& l : scene.light_sources) names.insert(l.name);
  std::map<std::string, std::shared_ptr<const PhotometricTable>> files;
  for (const toml::node& node : *list) {
    Light l = read_light(table(node, path, "[[lights]]"), scene.light_sources.size(), path, warnings, files,
                         scene.site ? scene.site->up : Site{}.up);
    if (!names.insert(l.name).second) throw invalid(at(path, node), "a second light named '" + l.name + "'");
    scene.light_sources.push_back(std::move(l));
  }
}

}  // namespace qmcrad::scene::detail
