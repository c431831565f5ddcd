#include "qmcrad/scene/scene.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "qmcrad/scene/sky.hpp"
#include "qmcrad/scene/surface.hpp"

#include "texture_bound.hpp"

namespace qmcrad::scene {

namespace {

bool finite(const Color& c) { return std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b); }
bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

std::string str(const Color& c) {
  return "[" + std::to_string(c.r) + ", " + std::to_string(c.g) + ", " + std::to_string(c.b) + "]";
}

SceneError invalid(const std::string& file, const std::string& what) { return {SceneError::Kind::Invalid, {file, 0}, what}; }

void check_material(const Material& m, const std::string& file) {
  const std::string who = "material '" + m.name + "'";
  if (!finite(m.reflectance) || !finite(m.emission)) throw invalid(file, who + " has a non-finite value");
  const double lo = std::min({m.reflectance.r, m.reflectance.g, m.reflectance.b});
  if (lo < 0) throw invalid(file, who + ": reflectance " + str(m.reflectance) + " is negative");
  if (m.is_mirror()) {
    if (m.reflectance.max() > 1) throw invalid(file, who + ": mirror reflectance " + str(m.reflectance) + " exceeds 1");
    if (m.emits()) throw invalid(file, who + ": a mirror cannot emit (emission " + str(m.emission) + ")");
    if (m.reflectance_map) throw invalid(file, who + ": a mirror's reflectance cannot be textured");
  }
  if (m.is_glass()) {
    if (!finite(m.transmittance) || !std::isfinite(m.ior)) throw invalid(file, who + " has a non-finite value");
    if (!(m.ior >= 1 && m.ior <= 4)) throw invalid(file, who + ": glass index " + std::to_string(m.ior) + " is not in [1, 4]");
    const double most = pane_limit(m.ior);
    if (std::min({m.transmittance.r, m.transmittance.g, m.transmittance.b}) < 0 || m.transmittance.max() > most)
      throw invalid(file, who + ": glass transmittance " + str(m.transmittance) + " is not in [0, " + std::to_string(most) +
                              "] (a lossless pane of index " + std::to_string(m.ior) + " transmits " + std::to_string(most) +
                              " at normal incidence; clear glass about 0.88)");
    if (m.emits()) throw invalid(file, who + ": glass cannot emit (emission " + str(m.emission) + ")");
    if (m.reflectance_map || m.emission_map) throw invalid(file, who + ": glass cannot be textured");
  }
  if (m.mask && (!std::isfinite(m.opacity) || !std::isfinite(m.alpha_cutoff) || m.opacity_channel > 3))
    throw invalid(file, who + ": a cut-out needs a finite opacity and cutoff and a channel of 0 to 3");
  if (m.diffuse() && (m.reflectance_map ? m.reflectance.max() > 1 : m.reflectance.max() >= 1)) {
    throw invalid(file, who + ": diffuse reflectance " + str(m.reflectance) +
                            " must be below 1 in every channel (the radiance series diverges at 1)");
  }
  if (std::min({m.emission.r, m.emission.g, m.emission.b}) < 0)
    throw invalid(file, who + ": emission " + str(m.emission) + " is negative");
}

// A streaming 64-bit hash of words: stable across runs and machines (no std::hash).
class Hasher {
 public:
  void add(std::uint64_t w) { h_ = mix(h_ ^ (w + 0x9e3779b97f4a7c15ULL + (h_ << 6) + (h_ >> 2))); }
  void add(double d) { add(std::bit_cast<std::uint64_t>(d == 0.0 ? 0.0 : d)); }  // -0 == +0
  void add(const Color& c) {
    add(c.r);
    add(c.g);
    add(c.b);
  }
  std::uint64_t value() const { return h_; }

 private:
  static std::uint64_t mix(std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  std::uint64_t h_ = 0x71c0de5ca1ab1e5ULL;
};

// Texture maps name textures and coordinate sets that exist, for every triangle.
void check_texture_maps(const Scene& s) {
  for (const Material& m : s.materials())
    for (const std::optional<TextureMap>& map : {m.reflectance_map, m.emission_map, m.opacity_map}) {
      if (!map) continue;
      const std::string who = "material '" + m.name + "'";
      if (map->texture >= s.textures().size() || !s.textures()[map->texture].image)
        throw invalid(s.source(),
                      who + " uses texture " + std::to_string(map->texture) + " of " + std::to_string(s.textures().size()));
      if (map->texcoord >= s.texcoords().size() || s.texcoords()[map->texcoord].size() != s.triangles().size())
        throw invalid(s.source(),
                      who + " reads texture coordinates set " + std::to_string(map->texcoord) + ", which not every triangle has");
      for (double a : map->transform)
        if (!std::isfinite(a)) throw invalid(s.source(), who + ": a texture transform is not finite");
    }
  for (const auto& set : s.texcoords())
    for (const auto& corners : set)
      for (const TexCoord& c : corners)
        if (!std::isfinite(c[0]) || !std::isfinite(c[1])) throw invalid(s.source(), "a texture coordinate is not finite");
}

// What textures add to the fingerprint: only textured materials' maps, their triangles'
// coordinates and their images, so that an untextured scene hashes as it always has.
void hash_textures(const Scene& s, Hasher& h) {
  std::vector<std::uint8_t> used(s.textures().size(), 0);
  for (std::size_t t = 0; t < s.triangles().size(); ++t) {
    const Material& m = s.material_of(t);
    if (m.mask) {
      h.add(m.opacity);
      h.add(m.alpha_cutoff);
      h.add(std::uint64_t{m.opacity_channel} + 0xc07);
    }
    for (const std::optional<TextureMap>& map : {m.reflectance_map, m.emission_map, m.opacity_map}) {
      if (!map) continue;
      used[map->texture] = 1;
      h.add(std::uint64_t{map->texture} + 0x7e4700);
      for (double a : map->transform) h.add(a);
      for (const TexCoord& c : s.texcoords()[map->texcoord][t]) {
        h.add(c[0]);
        h.add(c[1]);
      }
    }
  }
  for (std::size_t k = 0; k < s.textures().size(); ++k) {
    if (!used[k]) continue;
    const Texture& x = s.textures()[k];
    h.add(std::uint64_t{x.image->width} | (std::uint64_t{x.image->height} << 32));
    h.add(std::uint64_t{x.srgb} | std::uint64_t{static_cast<std::uint8_t>(x.wrap_s)} << 8 |
          std::uint64_t{static_cast<std::uint8_t>(x.wrap_t)} << 16 | std::uint64_t{static_cast<std::uint8_t>(x.filter)} << 24);
    const std::vector<std::uint8_t>& b = x.image->rgba;
    for (std::size_t i = 0; i < b.size(); i += 8) {
      std::uint64_t w = 0;
      for (std::size_t j = 0; j < 8 && i + j < b.size(); ++j) w |= std::uint64_t{b[i + j]} << (8 * j);
      h.add(w);
    }
    const std::vector<std::uint16_t>& b16 = x.image->rgba16;  // a 16-bit image's own values
    for (std::size_t i = 0; i < b16.size(); i += 4) {
      std::uint64_t w = 0;
      for (std::size_t j = 0; j < 4 && i + j < b16.size(); ++j) w |= std::uint64_t{b16[i + j]} << (16 * j);
      h.add(w);
    }
  }
}

}  // namespace

void validate_camera(const Camera& c, const Location& where) {
  auto fail = [&](const std::string& what) {
    return SceneError(SceneError::Kind::Invalid, where, "camera '" + c.name + "': " + what);
  };
  if (!is_finite(c.eye) || !is_finite(c.look_at) || !is_finite(c.up)) throw fail("non-finite eye, look_at or up");
  if (!(c.fov_y > 0 && c.fov_y < 180)) throw fail("fov_y " + std::to_string(c.fov_y) + " is outside (0, 180) degrees");
  const Vec3 forward = c.look_at - c.eye;
  if (length(forward) == 0) throw fail("eye and look_at are the same point");
  if (length(c.up) == 0) throw fail("up is the zero vector");
  // Parallel when the sine of the angle between them is below 1e-9: no image plane.
  if (length(cross(forward, c.up)) <= 1e-9 * length(forward) * length(c.up)) throw fail("up is parallel to the view direction");
  if (c.width == 0 || c.height == 0)
    throw fail("image size " + std::to_string(c.width) + "x" + std::to_string(c.height) + " has no pixels");
  if (std::uint64_t{c.width} * c.height > (std::uint64_t{1} << 28))
    throw fail("image size " + std::to_string(c.width) + "x" + std::to_string(c.height) + " exceeds 2^28 pixels");
}

double spot_falloff(const Light& spot, double cos_t) {
  const double ci = std::cos(spot.inner_cone), co = std::cos(spot.outer_cone);
  if (cos_t >= ci) return 1;
  if (!(cos_t > co)) return 0;
  const double ramp = (cos_t - co) / (ci - co);  // ci > co here: cos_t lies between them
  return ramp * ramp;
}

PolarFrame photometric_frame(const Light& l) {
  const Vec3 d = l.direction, x0 = l.c0, x90 = cross(-1.0 * d, x0);
  const auto system = l.table ? l.table->system : PhotometricTable::System::C;
  switch (system) {
    case PhotometricTable::System::B: return {-1.0 * x90, -1.0 * x0, d};
    case PhotometricTable::System::A: return {-1.0 * x0, x90, d};
    case PhotometricTable::System::C: break;
  }
  return {d, x0, x90};
}

double tilt_factor(const Light& l, const Vec3& up) {
  if (!l.table || l.table->tilt_angles.empty()) return 1;
  const Vec3 down = l.table->system != PhotometricTable::System::C ? -1.0 * l.c0 : l.direction;
  const double cos_tilt = std::clamp(-dot(down, up) / (length(down) * length(up)), -1.0, 1.0);
  return l.table->tilt_factor(std::acos(cos_tilt) * 180 / std::numbers::pi);
}

double intensity_solid_angle(const Light& light) {
  switch (light.kind) {
    case Light::Kind::Point: return 4 * std::numbers::pi;
    case Light::Kind::Spot: {
      // 2 pi times the integral over cos t in [-1, 1] of the falloff: 1 on [cos inner, 1],
      // the squared ramp on [cos outer, cos inner] (a third of its width).
      const double ci = std::cos(light.inner_cone), co = std::cos(light.outer_cone);
      return 2 * std::numbers::pi * ((1 - ci) + (ci - co) / 3);
    }
    case Light::Kind::Goniometric: return light.table ? light.table->flux : 0.0;
    case Light::Kind::Directional:
    case Light::Kind::Sky:
    case Light::Kind::Sun: break;
  }
  return 0;
}

Color sky_radiance(const Light& sky, const Vec3& w) {
  const double s = dot(w, sky.direction);  // the sine of the elevation
  if (s < 0) return sky.ground;
  if (!(s > 0)) return {};
  if (sky.sky_model == Light::SkyModel::Cie || sky.sky_model == Light::SkyModel::Perez)
    return (sky.sky_scale * sky_shape(sky, w)) * sky.irradiance;
  // Uniform: E_h = pi L. Overcast: E_h = integral of Lz (1 + 2 sin t) / 3 sin t over the
  // upper hemisphere = 2 pi Lz / 3 (1/2 + 2/3) = 7 pi Lz / 9.
  if (sky.sky_model == Light::SkyModel::Uniform) return (1 / std::numbers::pi) * sky.irradiance;
  return (9 / (7 * std::numbers::pi) * (1 + 2 * std::min(s, 1.0)) / 3) * sky.irradiance;
}

Color sun_radiance(const Light& sun) {
  const double r = std::sin(sun.angular_radius);
  return (1 / (std::numbers::pi * r * r)) * sun.irradiance;
}

std::span<const MaterialKindInfo> material_kind_catalogue() { return kMaterialKinds; }

std::string_view material_kind_name(MaterialKind kind) {
  for (const MaterialKindInfo& k : kMaterialKinds)
    if (k.kind == kind) return k.name;
  return "?";
}

const char* light_kind_name(Light::Kind kind) {
  switch (kind) {
    case Light::Kind::Point: return "point";
    case Light::Kind::Spot: return "spot";
    case Light::Kind::Directional: return "directional";
    case Light::Kind::Goniometric: return "goniometric";
    case Light::Kind::Sky: return "sky";
    case Light::Kind::Sun: return "sun";
  }
  return "?";
}

namespace {

bool non_negative(const Color& c) { return c.r >= 0 && c.g >= 0 && c.b >= 0 && std::isfinite(c.sum()); }

// A light source's invariants; its direction normalised.
void check_light(Light& l, const std::string& source) {
  auto fail = [&](const std::string& what) {
    return invalid(source, std::string(light_kind_name(l.kind)) + " light '" + l.name + "': " + what);
  };
  if (!is_finite(l.position) || !is_finite(l.direction)) throw fail("non-finite position or direction");
  const double len = length(l.direction);
  if (l.kind != Light::Kind::Point) {
    if (!(len > 0)) throw fail("its direction is the zero vector");
    l.direction = (1 / len) * l.direction;
  }
  if (!non_negative(l.intensity)) throw fail("its intensity must be finite and >= 0 in every channel");
  if (l.kind == Light::Kind::Goniometric) {
    if (!l.table || l.table->c.size() < 2 || l.table->gamma.empty()) throw fail("it has no photometric table");
    // c0 at right angles to the nadir: its part across it, made a unit vector.
    const Vec3 across = l.c0 - dot(l.c0, l.direction) * l.direction;
    if (!is_finite(l.c0) || !(length(across) > 1e-9 * length(l.c0)))
      throw fail("its c0 must not be parallel to its direction (the C = 0 half-plane needs a direction across it)");
    l.c0 = (1 / length(across)) * across;
  }
  if (!non_negative(l.irradiance)) throw fail("its illuminance must be finite and >= 0 in every channel");
  if (l.kind == Light::Kind::Sun && !(l.angular_radius > 0 && l.angular_radius <= 0.1))
    throw fail("its angular radius " + std::to_string(l.angular_radius * 180 / std::numbers::pi) + " degrees is not in (0, 5.7]");
  if (l.kind == Light::Kind::Sky) {
    if (!non_negative(l.ground)) throw fail("its ground radiance must be finite and >= 0 in every channel");
    if (l.sky_model == Light::SkyModel::Cie) {
      if (l.cie_type < 1 || l.cie_type > 15) throw fail("CIE sky type " + std::to_string(l.cie_type) + " is not one of 1 to 15");
      if (!is_finite(l.sun) || !(length(l.sun) > 0)) throw fail("the direction of its sun is the zero vector");
      l.sun = (1 / length(l.sun)) * l.sun;
      l.sky_scale = 1 / cie_shape_integral(l);  // the sky brings its irradiance to a horizontal plane
    }
    if (l.sky_model == Light::SkyModel::Perez) {
      for (const double c : l.perez)
        if (!std::isfinite(c)) throw fail("its Perez coefficients must be finite");
      if (!is_finite(l.sun) || !(length(l.sun) > 0)) throw fail("the direction of its sun is the zero vector");
      l.sun = (1 / length(l.sun)) * l.sun;
      const double integral = sky_shape_integral(l);
      if (!(integral > 0)) throw fail("its Perez luminance is nowhere positive");
      l.sky_scale = 1 / integral;
    }
  }
  if (l.kind == Light::Kind::Spot &&
      !(l.inner_cone >= 0 && l.inner_cone <= l.outer_cone && l.outer_cone > 0 && l.outer_cone <= std::numbers::pi))
    throw fail("its cones (inner " + std::to_string(l.inner_cone * 180 / std::numbers::pi) + ", outer " +
               std::to_string(l.outer_cone * 180 / std::numbers::pi) + " degrees) need 0 <= inner <= outer <= 180, outer > 0");
}

// A site's invariants; its up made a unit vector and its north one at right angles to it.
void check_site(Site& site, const std::string& source) {
  if (!(std::abs(site.latitude) <= 90) || !(std::abs(site.longitude) <= 180) || !(std::abs(site.time_zone) <= 18) ||
      !std::isfinite(site.elevation))
    throw invalid(source, "the site's latitude, longitude or time zone is out of range, or its elevation not finite");
  if (!is_finite(site.up) || !(length(site.up) > 0)) throw invalid(source, "the site's up is the zero vector");
  site.up = (1 / length(site.up)) * site.up;
  const Vec3 across = site.north - dot(site.north, site.up) * site.up;
  if (!is_finite(site.north) || !(length(across) > 1e-6 * length(site.north)))
    throw invalid(source, "the site's north must not be parallel to its up");
  site.north = (1 / length(across)) * across;
}

}  // namespace

Scene::Scene(SceneDescription description) : d_(std::move(description)) {
  const std::size_t n = d_.triangles.size();
  if (d_.two_sided.empty()) d_.two_sided.assign(n, 0);
  // Surfaces: triangles given none (a scene made in code, triangles appended to a loaded
  // one) are the surface "scene".
  if (d_.triangle_surface.size() < n) {
    auto named = std::find(d_.surface_names.begin(), d_.surface_names.end(), "scene");
    if (named == d_.surface_names.end()) named = d_.surface_names.insert(d_.surface_names.end(), "scene");
    d_.triangle_surface.resize(n, static_cast<std::uint32_t>(named - d_.surface_names.begin()));
  }
  for (Light& l : d_.light_sources) check_light(l, d_.source);  // (directions made unit vectors)
  if (d_.site) check_site(*d_.site, d_.source);
  check();
  // A pane is two-sided whatever its file says: light crosses it both ways (the ray
  // caster's edge rule for one-sided faces, RayCaster::settle, must not skip it).
  for (std::size_t t = 0; t < n; ++t)
    if (d_.materials[d_.triangle_material[t]].is_glass()) d_.two_sided[t] = 1;
  derive();
}

void Scene::check() const {
  const std::size_t n = d_.triangles.size();
  const std::string& source = d_.source;
  if (d_.triangle_material.size() != n) throw invalid(source, "internal: one material index per triangle is needed");
  if (d_.two_sided.size() != n) throw invalid(source, "internal: one sidedness flag per triangle is needed");
  if (d_.triangle_surface.size() != n) throw invalid(source, "internal: one surface index per triangle is needed");
  for (std::uint32_t k : d_.triangle_surface)
    if (k >= d_.surface_names.size()) throw invalid(source, "internal: a surface index out of range");
  if (n == 0) throw invalid(source, "the scene has no triangles");
  for (const Material& m : d_.materials) check_material(m, source);
  for (const Portal& p : d_.portals) {
    const std::string who = "portal '" + p.name + "'";
    const std::string& at = p.where.empty() ? source : p.where;
    if (!finite(p.corner) || !finite(p.u) || !finite(p.v)) throw invalid(at, who + " has a non-finite value");
    const double lu = length(p.u), lv = length(p.v);
    if (!(lu > 0 && lv > 0)) throw invalid(at, who + ": its edges u and v must not be zero");
    // At right angles to 1e-6 (the rectangle's sampling assumes it; a window drawn by
    // hand in a file is exact, one taken from a mesh's bounding rectangle is too).
    if (std::abs(dot(p.u, p.v)) > 1e-6 * lu * lv)
      throw invalid(at, who + ": a portal is a rectangle: u and v must be at right angles");
  }
  check_texture_maps(*this);
  for (std::size_t v = 0; v < d_.vertices.size(); ++v)
    if (!is_finite(d_.vertices[v])) throw invalid(source, "vertex " + std::to_string(v + 1) + " is not finite");
  for (std::size_t t = 0; t < n; ++t) {
    for (std::uint32_t v : d_.triangles[t])
      if (v >= d_.vertices.size())
        throw invalid(source, "triangle " + std::to_string(t) + " uses vertex " + std::to_string(v) + " of " +
                                  std::to_string(d_.vertices.size()));
    if (d_.triangle_material[t] >= d_.materials.size())
      throw invalid(source, "triangle " + std::to_string(t) + " uses material " + std::to_string(d_.triangle_material[t]) +
                                " of " + std::to_string(d_.materials.size()));
  }
}

void Scene::derive() {
  const std::size_t n = d_.triangles.size();
  for (const Texture& x : d_.textures) texture_max_.push_back(detail::rgb(x.max()));
  if (std::any_of(d_.materials.begin(), d_.materials.end(), [](const Material& m) { return m.emits() && m.emission_map; })) {
    emission_bound_.resize(n);
    for (std::size_t t = 0; t < n; ++t) {
      const Material& m = material_of(t);
      emission_bound_[t] = m.emits() && m.emission_map ? detail::texel_bound(*this, t) : m.emission;
    }
  }
  bounds_.lo = bounds_.hi = d_.vertices[d_.triangles[0][0]];
  for (std::size_t t = 0; t < n; ++t)
    for (std::uint32_t v : d_.triangles[t]) {
      const Vec3 p = d_.vertices[v];
      bounds_.lo = {std::min(bounds_.lo.x, p.x), std::min(bounds_.lo.y, p.y), std::min(bounds_.lo.z, p.z)};
      bounds_.hi = {std::max(bounds_.hi.x, p.x), std::max(bounds_.hi.y, p.y), std::max(bounds_.hi.z, p.z)};
    }
  // Frames from coordinates relative to the centre: a scene far from the origin keeps the
  // precision of one at the origin.
  const Vec3 c = bounds_.centre();
  area_.assign(n, 0);
  normal_.assign(n, {});
  for (std::size_t t = 0; t < n; ++t) {
    const TriangleFrame f = triangle_frame(vertex(t, 0) - c, vertex(t, 1) - c, vertex(t, 2) - c);
    area_[t] = f.area;
    normal_[t] = f.normal;
    total_area_ += f.area;
    const Material& m = material_of(t);
    if (m.emits() && f.area > 0) {
      const Color p = (std::numbers::pi * f.area) * (m.emission_map ? mean_emission(t, kWholeTriangle) : m.emission);
      lights_.push_back(static_cast<std::uint32_t>(t));
      light_power_.push_back(p);
      total_power_ += p;
    }
  }
}

double Scene::max_diffuse_reflectance() const {
  double rho = 0;
  for (const Material& m : d_.materials)
    if (m.diffuse()) {
      const Color most = m.reflectance_map ? m.reflectance * texture_max_[m.reflectance_map->texture] : m.reflectance;
      rho = std::max(rho, std::min(most.max(), m.reflectance_map ? kMaxTexturedReflectance : 1.0));
    }
  return rho;
}

std::uint64_t Scene::fingerprint() const {
  Hasher h;
  h.add(std::uint64_t{d_.vertices.size()});
  for (const Vec3& v : d_.vertices) {
    h.add(v.x);
    h.add(v.y);
    h.add(v.z);
  }
  h.add(std::uint64_t{d_.triangles.size()});
  for (std::size_t t = 0; t < d_.triangles.size(); ++t) {
    for (std::uint32_t v : d_.triangles[t]) h.add(std::uint64_t{v});
    const Material& m = material_of(t);
    h.add(m.reflectance);
    h.add(m.emission);
    // The kind's low bit, the sidedness, then the kind's other bits: a mirror hashes as the
    // flag this word once held (a kind of its own before there were kinds).
    const auto kind = static_cast<std::uint64_t>(m.kind);
    h.add((kind & 1) | (std::uint64_t{d_.two_sided.empty() ? 0u : d_.two_sided[t]} << 1) | (kind >> 1 << 2));
    if (m.is_glass()) {  // (the other kinds hash as they did before glass)
      h.add(m.transmittance);
      h.add(m.ior);
    }
  }
  hash_textures(*this, h);
  // Light sources after the d_.triangles: a scene without them hashes as it always has.
  for (const Light& l : d_.light_sources) {
    h.add(std::uint64_t{static_cast<std::uint8_t>(l.kind)} + 0x11600);
    h.add(l.position.x);
    h.add(l.position.y);
    h.add(l.position.z);
    h.add(l.direction.x);
    h.add(l.direction.y);
    h.add(l.direction.z);
    h.add(l.intensity);
    h.add(l.irradiance);
    h.add(l.inner_cone);
    h.add(l.outer_cone);
    h.add(std::uint64_t{static_cast<std::uint8_t>(l.sky_model)});
    // What daylight added, only where it is set: the older lights hash as they did.
    if (l.kind == Light::Kind::Sun) h.add(l.angular_radius);
    if (l.sky_model == Light::SkyModel::Cie) {
      h.add(std::uint64_t(l.cie_type));
      h.add(l.sun.x);
      h.add(l.sun.y);
      h.add(l.sun.z);
    }
    if (l.sky_model == Light::SkyModel::Perez) {
      for (const double c : l.perez) h.add(c);
      h.add(l.sun.x);
      h.add(l.sun.y);
      h.add(l.sun.z);
    }
    if (l.ground.sum() > 0) h.add(l.ground);
    if (l.table) {
      h.add(l.c0.x);
      h.add(l.c0.y);
      h.add(l.c0.z);
      // Type C adds nothing, so that earlier solution files of luminaire scenes still match.
      if (l.table->system != PhotometricTable::System::C) h.add(static_cast<std::uint64_t>(l.table->system));
      for (const double a : l.table->c) h.add(a);
      for (const double a : l.table->gamma) h.add(a);
      for (const double v : l.table->candela) h.add(v);
    }
  }
  return h.value();
}

namespace {

// The nearest triangle along the ray p + t d (t > 0), by Moller-Trumbore over every
// triangle (a few rays when a scene has no camera: no acceleration structure needed), or
// nothing. The determinant's threshold and the t > 1e-9 diagonal keep grazing and
// self-hits out; it is a framing test, not a renderer.
std::optional<std::size_t> first_hit(const Scene& s, Vec3 p, Vec3 d) {
  std::optional<std::size_t> best;
  double best_t = std::numeric_limits<double>::infinity();
  const double eps = 1e-9 * std::max(s.bounds().diagonal(), 1e-300);
  for (std::size_t t = 0; t < s.triangle_count(); ++t) {
    const Vec3 a = s.vertex(t, 0), e1 = s.vertex(t, 1) - a, e2 = s.vertex(t, 2) - a;
    const Vec3 q = cross(d, e2);
    const double det = dot(e1, q);
    if (std::abs(det) < 1e-300) continue;
    const Vec3 o = p - a;
    const double u = dot(o, q) / det;
    if (u < 0 || u > 1) continue;
    const Vec3 r = cross(o, e1);
    const double v = dot(d, r) / det;
    if (v < 0 || u + v > 1) continue;
    const double h = dot(e2, r) / det;
    if (h > eps && h < best_t) best_t = h, best = t;
  }
  return best;
}

// Whether p is in a room: along each of the 6 axes and the 8 diagonals the first surface
// met faces p (or is two-sided). An open backdrop, an object seen from outside or a box
// with a missing wall lets some ray escape or meet a back face.
bool enclosed(const Scene& s, Vec3 p) {
  for (int x = -1; x <= 1; ++x)
    for (int y = -1; y <= 1; ++y)
      for (int z = -1; z <= 1; ++z) {
        if (std::abs(x) + std::abs(y) + std::abs(z) == 2 || (x == 0 && y == 0 && z == 0)) continue;
        const Vec3 d{double(x), double(y), double(z)};
        const auto t = first_hit(s, p, d);
        if (!t || (!s.is_two_sided(*t) && dot(s.normal()[*t], d) >= 0)) return false;
      }
  return true;
}

}  // namespace

Camera frame_camera(const Scene& s, Framing framing) {
  const Vec3 c = s.bounds().centre();
  const Vec3 extent = s.bounds().hi - s.bounds().lo;
  Camera cam;
  cam.name = "auto";
  cam.look_at = c;
  if (extent.z > 0 && enclosed(s, c)) {
    cam.fov_y = 60;
    cam.eye = c - Vec3{0, 0, 0.45 * extent.z};
  } else {
    cam.fov_y = 40;
    const double radius = std::max(0.5 * s.bounds().diagonal(), 1e-9);
    const double side = framing == Framing::GltfFront ? 1.0 : -1.0;
    cam.eye = c + Vec3{0, 0, side * radius / std::sin(cam.fov_y * std::numbers::pi / 360.0)};
  }
  return cam;
}

void make_analytic(Scene& scene, const Color& rho, const Color& emission) {
  SceneDescription d = scene.description();
  make_analytic(d, rho, emission);
  scene = Scene(std::move(d));
}

void make_analytic(SceneDescription& d, const Color& rho, const Color& emission) {
  d.light_sources.clear();  // L = L0 / (1 - rho) holds for the surfaces' emission alone
  for (Material& m : d.materials) {
    if (m.is_mirror()) {
      m.reflectance = {1, 1, 1};
      m.emission = {};
    } else {
      m.kind = MaterialKind::Diffuse;  // glass too: the closed form has no pane
      m.reflectance = rho;
      m.emission = emission;
    }
  }
}

}  // namespace qmcrad::scene
