// [sky] of a scene file (internal; tables.hpp): where a sky model, and the site and sun
// that place it, are read.

#include "qmcrad/scene/photometry.hpp"

#include "tables.hpp"

namespace qmcrad::scene::detail {

// [sky]: a light source named "sky" of a type (uniform, overcast), its illuminance on an
// unobstructed horizontal plane (lx), a colour and the zenith (up, default +y).
void read_sky(const toml::table& root, const std::string& path, Diagnostics& warnings, SceneDescription& scene) {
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

}  // namespace qmcrad::scene::detail
