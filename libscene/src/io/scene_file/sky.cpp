// [sky] of a scene file (internal; tables.hpp): where a sky model, its ground and the sun
// that [site] and a time place are read (docs/DAYLIGHT.md).

#include "qmcrad/scene/sky.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "qmcrad/scene/photometry.hpp"

#include "tables.hpp"

namespace qmcrad::scene::detail {

namespace {

// A date: TOML's own (2026-03-21) or a string "2026-03-21".
void read_date(const toml::node& n, const std::string& path, LocalTime& t) {
  if (const toml::value<toml::date_time>* v = n.as_date_time()) {  // a date-time: its date and time (no offset)
    const toml::date_time* dt = &v->get();
    if (dt->offset) throw invalid(at(path, n), "[sky] date: give the local standard time without an offset");
    t.year = dt->date.year, t.month = dt->date.month, t.day = dt->date.day;
    t.hours = dt->time.hour + dt->time.minute / 60.0 + (dt->time.second + dt->time.nanosecond * 1e-9) / 3600;
    return;
  }
  int y = 0, m = 0, d = 0;
  char end = 0;
  if (const toml::value<toml::date>* v = n.as_date()) {
    y = v->get().year, m = v->get().month, d = v->get().day;
  } else if (n.is_string() && std::sscanf(text(n, path, "date").c_str(), "%d-%d-%d%c", &y, &m, &d, &end) == 3) {
  } else {
    throw invalid(at(path, n), "[sky] date must be a date (2026-03-21, as TOML writes it or as a string)");
  }
  if (!valid_date(y, m, d) || y < -2000 || y > 6000) throw invalid(at(path, n), "[sky] date is not a date of the calendar");
  t.year = y, t.month = m, t.day = d;
}

// A time of day: TOML's own (10:30:00) or a string "10:30" or "10:30:15", in [00:00, 24:00].
double read_time(const toml::node& n, const std::string& path) {
  int h = 0, m = 0;
  double s = 0;
  char end = 0;
  if (const toml::value<toml::time>* v = n.as_time()) {
    h = v->get().hour, m = v->get().minute, s = v->get().second + v->get().nanosecond * 1e-9;
  } else if (const std::string str = n.is_string() ? text(n, path, "time") : std::string();
             std::sscanf(str.c_str(), "%d:%d:%lf%c", &h, &m, &s, &end) != 3 &&
             std::sscanf(str.c_str(), "%d:%d%c", &h, &m, &end) != 2) {
    throw invalid(at(path, n), "[sky] time must be a time of day (10:30 or 10:30:00, local standard time)");
  }
  const double hours = h + m / 60.0 + s / 3600;
  if (h < 0 || m < 0 || m > 59 || s < 0 || s >= 60 || hours > 24)
    throw invalid(at(path, n), "[sky] time is not a time of day in [00:00, 24:00]");
  return hours;
}

// Illuminance (lx) of key, required.
double lux(const toml::table& t, const char* key, const std::string& path, const Location& where, const char* why) {
  const std::optional<double> v = strength(t, key, path, "[sky]");
  if (!v)
    throw invalid(where,
                  std::string("[sky] needs ") + (std::string(key) == "illuminance" ? "an illuminance" : key) + " (" + why + ")");
  return *v;
}

// The day of the year (1 to 366) of a date.
int day_of_year(const LocalTime& d) {
  static constexpr int kBefore[12] = {0, 31, 59, 90, 120, 151, 181, 212, 243, 273, 304, 334};
  const bool leap = (d.year % 4 == 0 && d.year % 100 != 0) || d.year % 400 == 0;
  return kBefore[d.month - 1] + d.day + (leap && d.month > 2 ? 1 : 0);
}

// [sky] type = "perez": its coefficients (l.perez) and its diffuse horizontal illuminance
// (l.irradiance, white: the caller tints it) from the direct normal and diffuse horizontal
// illuminances (lx) or irradiances (W/m^2), or both pairs (the irradiances give the sky's
// clearness and brightness, as the model defines them; the illuminances, its light: a
// weather file measures both), at the sun's altitude (degrees) of the date; the sun's
// direct normal illuminance returned, and sun set when the file does not say (a sun where
// the direct light is above 0).
double read_perez(const toml::table& t, const std::string& path, const Location& where, const LocalTime& when, double altitude,
                  Light& l, bool& sun) {
  if (t.get("illuminance") && t.get("diffuse_horizontal_illuminance"))
    throw invalid(at(path, *t.get("illuminance")),
                  "[sky]: illuminance and diffuse_horizontal_illuminance say the same: give one");
  const char* diffuse_lx = t.get("illuminance") ? "illuminance" : "diffuse_horizontal_illuminance";
  const int lx = (t.get(diffuse_lx) ? 1 : 0) + (t.get("direct_normal_illuminance") ? 1 : 0);
  const int wm2 = (t.get("diffuse_horizontal_irradiance") ? 1 : 0) + (t.get("direct_normal_irradiance") ? 1 : 0);
  if (lx + wm2 == 0 || lx == 1 || wm2 == 1)
    throw invalid(where,
                  "[sky] type = \"perez\" needs direct_normal_illuminance and diffuse_horizontal_illuminance (lx), or "
                  "direct_normal_irradiance and diffuse_horizontal_irradiance (W/m^2), or both pairs: whole pairs");
  const auto pair = [&](bool in_lx, PerezInput& in) {
    const char* diffuse = in_lx ? diffuse_lx : "diffuse_horizontal_irradiance";
    const char* direct = in_lx ? "direct_normal_illuminance" : "direct_normal_irradiance";
    in.illuminance = in_lx;
    in.diffuse_horizontal =
        lux(t, diffuse, path, where, in_lx ? "lx of the sky on an unobstructed horizontal plane" : "W/m^2 of the sky");
    in.direct_normal = lux(t, direct, path, where, in_lx ? "lx on a plane facing the sun" : "W/m^2 on a plane facing the sun");
    if (!(in.diffuse_horizontal > 0)) throw invalid(at(path, *t.get(diffuse)), std::string("[sky] ") + diffuse + " must be > 0");
  };
  PerezInput in;
  pair(wm2 == 0, in);
  PerezInput given_lx;
  if (lx && wm2) pair(true, given_lx);
  if (const toml::node* n = t.get("precipitable_water")) in.precipitable_water = number(*n, path, "precipitable_water");
  if (!(altitude > 0))
    throw invalid(where, "[sky]: a Perez sky needs the sun above the horizon (altitude " + std::to_string(altitude) + ")");
  in.sun_zenith_deg = 90 - altitude;
  in.day_of_year = day_of_year(when);
  PerezSky p;
  try {
    p = perez_sky(in);
  } catch (const std::invalid_argument& e) {
    throw invalid(where, std::string("[sky]: ") + e.what());
  }
  if (lx && wm2) {
    p.diffuse_horizontal_illuminance = given_lx.diffuse_horizontal;
    p.direct_normal_illuminance = given_lx.direct_normal;
  }
  l.perez = p.coefficients;
  l.irradiance = (p.diffuse_horizontal_illuminance / kLuminousEfficacy) * Color{1, 1, 1};
  if (!t.get("sun")) sun = p.direct_normal_illuminance > 0;
  return p.direct_normal_illuminance;
}

// [sky]'s sun position: from date and time at the site, or given (altitude and azimuth,
// degrees, the azimuth clockwise from north), as Radiance's -ang takes it; a Perez sky
// still needs the date (the Earth's distance from the sun), read into when.
SunPosition read_sun_position(const toml::table& t, const std::string& path, const Location& where, const Site& site, bool perez,
                              LocalTime& when) {
  const bool given = t.get("altitude") || t.get("azimuth");
  if (given && (!t.get("altitude") || !t.get("azimuth")))
    throw invalid(where, "[sky]: the sun's position given needs both altitude and azimuth (degrees)");
  const toml::node* date = t.get("date");
  if (!given && (!date || (!date->is_date_time() && !t.get("time"))))
    throw invalid(where,
                  "[sky]: the sun's position needs a date and a time (local standard time of [site] time_zone), "
                  "or its altitude and azimuth");
  if (given && perez && !date) throw invalid(where, "[sky]: a Perez sky needs a date (the Earth's distance from the sun)");
  if (date) read_date(*date, path, when);  // a date-time holds the time as well
  if (date && !date->is_date_time() && t.get("time")) when.hours = read_time(*t.get("time"), path);
  SunPosition p;
  if (given) {
    p.altitude_deg = number(*t.get("altitude"), path, "altitude");
    p.azimuth_deg = number(*t.get("azimuth"), path, "azimuth");
    if (!(p.altitude_deg >= -90 && p.altitude_deg <= 90))
      throw invalid(at(path, *t.get("altitude")), "[sky] altitude must be in [-90, 90] degrees");
  } else {
    p = sun_position(site, when);
  }
  return p;
}

// [sky] replaces: the lights (by name: a mesh file's, such as Blender's sun lamp, which its
// glTF exporter writes as a directional light) that the sky's sun stands for, each a
// directional light or a sun; their indices in the scene's lights.
std::vector<std::size_t> replaced_lights(const toml::table& t, const std::string& path, const SceneDescription& scene) {
  std::vector<std::size_t> out;
  const toml::node* n = t.get("replaces");
  if (!n) return out;
  std::vector<const toml::node*> names;
  if (const toml::array* a = n->as_array())
    for (const toml::node& e : *a) names.push_back(&e);
  else
    names.push_back(n);
  for (const toml::node* e : names) {
    const std::string name = text(*e, path, "[sky] replaces");
    std::size_t k = 0;
    while (k < scene.light_sources.size() && scene.light_sources[k].name != name) ++k;
    if (k == scene.light_sources.size()) {
      std::string known;
      for (const Light& l : scene.light_sources) known += (known.empty() ? "" : ", ") + l.name;
      throw invalid(at(path, *e), "[sky] replaces '" + name +
                                      "': no light of that name (the scene's: " + (known.empty() ? "none" : known) + ")");
    }
    const Light::Kind kind = scene.light_sources[k].kind;
    if (kind != Light::Kind::Directional && kind != Light::Kind::Sun)
      throw invalid(at(path, *e), "[sky] replaces '" + name + "': a sky's sun replaces a directional light, not a " +
                                      light_kind_name(kind) + " one");
    out.push_back(k);
  }
  std::sort(out.begin(), out.end());  // (erased from the last)
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace

// [sky]: a light source named "sky" of a type (uniform, overcast, cie with cie_type), its
// diffuse illuminance on an unobstructed horizontal plane (lx), a colour and the zenith (up,
// default +y, or [site]'s); the sun (sun = true, direct_normal_illuminance) and the CIE
// sky's indicatrix placed by [site], date and time; a Lambertian ground below the horizon
// of ground_reflectance (0.2 for a CIE sky, else 0), lit by the sky and the sun.
void read_sky(const toml::table& root, const std::string& path, Diagnostics& warnings, SceneDescription& scene) {
  const toml::node* node = root.get("sky");
  if (!node) return;
  const toml::table& t = table(*node, path, "[sky]");
  warn_unknown(t,
               {"type", "cie_type", "illuminance", "color", "up", "date", "time", "sun", "direct_normal_illuminance",
                "diffuse_horizontal_illuminance", "direct_normal_irradiance", "diffuse_horizontal_irradiance",
                "precipitable_water", "sun_diameter", "ground_reflectance", "replaces", "altitude", "azimuth"},
               path, "[sky]", warnings);
  const Location where = at(path, *node);
  Light l;
  l.kind = Light::Kind::Sky;
  l.name = "sky";
  const std::string type = t.get("type") ? text(*t.get("type"), path, "type") : "uniform";
  if (type == "uniform")
    l.sky_model = Light::SkyModel::Uniform;
  else if (type == "overcast")
    l.sky_model = Light::SkyModel::Overcast;
  else if (type == "cie")
    l.sky_model = Light::SkyModel::Cie;
  else if (type == "perez")
    l.sky_model = Light::SkyModel::Perez;
  else
    throw invalid(at(path, *t.get("type")), "[sky]: unknown type '" + type + "' (uniform, overcast, cie or perez)");
  const bool perez = l.sky_model == Light::SkyModel::Perez;
  if (l.sky_model == Light::SkyModel::Cie) {
    const toml::node* n = t.get("cie_type");
    if (!n) throw invalid(where, "[sky] type = \"cie\" needs cie_type, 1 to 15 (ISO 15469's general standard skies)");
    const double v = number(*n, path, "cie_type");
    if (v != std::floor(v) || v < 1 || v > 15) throw invalid(at(path, *n), "[sky] cie_type must be an integer of 1 to 15");
    l.cie_type = static_cast<int>(v);
  } else if (t.get("cie_type")) {
    warnings.push_back({at(path, *t.get("cie_type")), "[sky] cie_type applies to type = \"cie\" only (ignored)"});
  }
  const double lx = perez ? 0.0 : lux(t, "illuminance", path, where, "lx of the sky alone on an unobstructed horizontal plane");
  const Color hue = light_hue(t, path, "[sky]");
  l.irradiance = (lx / kLuminousEfficacy) * hue;
  l.direction = scene.site ? scene.site->up : (t.get("up") ? vec3(*t.get("up"), path, "up") : Vec3{0, 1, 0});
  if (!(length(l.direction) > 0)) throw invalid(at(path, *t.get("up")), "[sky]: up is the zero vector");
  l.direction = (1 / length(l.direction)) * l.direction;
  for (const Light& other : scene.light_sources)
    if (other.name == "sky") throw invalid(where, "[sky]: a light is already named 'sky'");

  // The sun's position, where the sky or a sun needs it.
  bool sun = t.get("sun") && boolean(*t.get("sun"), path, "sun");
  const scene::CieSkyType* cie = l.sky_model == Light::SkyModel::Cie ? &cie_sky_type(l.cie_type) : nullptr;
  const bool placed = sun || perez || (cie && (cie->c != 0 || cie->e != 0));
  double altitude = 90, direct_normal = 0;
  if (placed) {
    if (!scene.site) throw invalid(where, "[sky]: the sun's position needs a [site] (latitude, longitude, time_zone)");
    LocalTime when;
    const SunPosition p = read_sun_position(t, path, where, *scene.site, perez, when);
    altitude = p.altitude_deg;
    if (perez) direct_normal = read_perez(t, path, where, when, altitude, l, sun);
    l.sun = sky_direction(*scene.site, p.altitude_deg, p.azimuth_deg);
    if (altitude <= 0)
      warnings.push_back({where, "[sky]: the sun is below the horizon then (altitude " + std::to_string(altitude) + " degrees)" +
                                     (sun ? ": no sun" : "")});
  }
  if (perez) l.irradiance = l.irradiance * hue;
  const std::vector<std::size_t> replaced = replaced_lights(t, path, scene);
  if (!replaced.empty() && !sun)
    warnings.push_back({where, "[sky] replaces the scene's sun, but gives none of its own (sun = true): the scene has no sun"});
  Light s;
  if (sun && altitude > 0) {
    s.kind = Light::Kind::Sun;
    s.name = "sun";
    s.direction = -1.0 * l.sun;
    if (!perez && !t.get("direct_normal_illuminance") && !replaced.empty())
      s.irradiance = scene.light_sources[replaced.front()].irradiance;  // the file's sun, moved to where the site puts it
    else
      s.irradiance = (perez ? direct_normal : lux(t, "direct_normal_illuminance", path, where, "lx on a plane facing the sun")) /
                     kLuminousEfficacy * hue;
    if (const toml::node* n = t.get("sun_diameter")) {
      const double deg = number(*n, path, "sun_diameter");
      if (!(deg > 0 && deg <= 10)) throw invalid(at(path, *n), "[sky] sun_diameter must be in (0, 10] degrees");
      s.angular_radius = deg / 2 * std::numbers::pi / 180;
    }
  }
  // The ground: rho_g (E_h of the sky and of the sun) / pi below the horizon.
  const double rho =
      t.get("ground_reflectance") ? number(*t.get("ground_reflectance"), path, "ground_reflectance") : (cie || perez ? 0.2 : 0.0);
  if (!(rho >= 0 && rho < 1)) throw invalid(at(path, *t.get("ground_reflectance")), "[sky] ground_reflectance must be in [0, 1)");
  const Color sun_h = s.kind == Light::Kind::Sun ? std::sin(altitude * std::numbers::pi / 180) * s.irradiance : Color{};
  l.ground = (rho / std::numbers::pi) * (l.irradiance + sun_h);
  for (auto k = replaced.rbegin(); k != replaced.rend(); ++k)
    scene.light_sources.erase(scene.light_sources.begin() + static_cast<std::ptrdiff_t>(*k));
  scene.light_sources.push_back(l);
  if (s.kind == Light::Kind::Sun) scene.light_sources.push_back(s);
}

}  // namespace qmcrad::scene::detail
