// [site] of a scene file (internal; tables.hpp): where the building stands, which places
// the sun and a sky that depends on it (docs/DAYLIGHT.md).

#include <cmath>
#include <cstdio>

#include "tables.hpp"

namespace qmcrad::scene::detail {

namespace {

std::string shortest(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

double in_range(const toml::table& t, const char* key, double lo, double hi, const std::string& path) {
  const toml::node* n = t.get(key);
  const double v = number(*n, path, std::string("[site] ") + key);
  if (!(v >= lo && v <= hi))
    throw invalid(at(path, *n),
                  std::string("[site] ") + key + " " + shortest(v) + " is not in [" + shortest(lo) + ", " + shortest(hi) + "]");
  return v;
}

}  // namespace

// [site]: latitude and longitude (degrees, north and east positive), time_zone (hours east
// of UTC, standard time), elevation (m, 0), up (the zenith: [sky] up, else +y) and north
// (the scene's direction of north: -z, or +y where up is along z).
void read_site(const toml::table& root, const std::string& path, Diagnostics& warnings, SceneDescription& scene) {
  const toml::node* node = root.get("site");
  if (!node) return;
  const toml::table& t = table(*node, path, "[site]");
  warn_unknown(t, {"latitude", "longitude", "time_zone", "elevation", "north", "up"}, path, "[site]", warnings);
  for (const char* key : {"latitude", "longitude", "time_zone"})
    if (!t.get(key))
      throw invalid(at(path, *node), std::string("[site] needs ") + key +
                                         " (latitude and longitude in degrees, north and east positive; time_zone in hours "
                                         "east of UTC, standard time)");
  Site site;
  site.latitude = in_range(t, "latitude", -90, 90, path);
  site.longitude = in_range(t, "longitude", -180, 180, path);
  site.time_zone = in_range(t, "time_zone", -18, 18, path);
  if (t.get("elevation")) site.elevation = in_range(t, "elevation", -500, 9000, path);
  const toml::table* sky = root.get("sky") ? root.get("sky")->as_table() : nullptr;
  const toml::node* up = t.get("up") ? t.get("up") : (sky ? sky->get("up") : nullptr);
  if (up) site.up = vec3(*up, path, "up");
  if (!(length(site.up) > 0)) throw invalid(at(path, *up), "[site]: up is the zero vector");
  site.up = (1 / length(site.up)) * site.up;
  if (t.get("up") && sky && sky->get("up")) {
    const Vec3 other = vec3(*sky->get("up"), path, "up");
    if (!(length(other) > 0) || dot((1 / length(other)) * other, site.up) < 1 - 1e-9)
      throw invalid(at(path, *sky->get("up")), "[sky] up contradicts [site] up");
  }
  if (const toml::node* n = t.get("north")) {
    site.north = vec3(*n, path, "north");
    const Vec3 across = site.north - dot(site.north, site.up) * site.up;
    if (!(length(across) > 1e-6 * length(site.north)))
      throw invalid(at(path, *n), "[site]: north must not be parallel to up (nor the zero vector)");
    site.north = (1 / length(across)) * across;
  } else {
    const Vec3 guess = std::abs(site.up.z) > 0.9 ? Vec3{0, 1, 0} : Vec3{0, 0, -1};
    const Vec3 across = guess - dot(guess, site.up) * site.up;
    site.north = (1 / length(across)) * across;
  }
  scene.site = site;
}

}  // namespace qmcrad::scene::detail
