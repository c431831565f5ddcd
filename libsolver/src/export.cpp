// A solution's exports (export.hpp): CSV, PLY and glTF.

#include "qmcrad/solver/export.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "qmcrad/scene/export.hpp"
#include "qmcrad/solver/photometry.hpp"

namespace qmcrad::solver {

std::string solution_csv(const Solution& s, const scene::Scene& scene) {
  char buf[800];
  // Illuminance of the front side (photometry.hpp); a mirror's is not tallied: empty.
  const std::vector<scene::Color> E = irradiance(s);
  auto lux = [&](std::size_t i) {
    if (s.mirror[i]) return std::string();
    char v[32];
    std::snprintf(v, sizeof v, "%.9g", illuminance_lux(E[i]));
    return std::string(v);
  };
  if (s.per_triangle()) {
    std::string out = "triangle,area,emitted_r,emitted_g,emitted_b,reflected_r,reflected_g,reflected_b,illuminance_lux\n";
    for (std::size_t t = 0; t < s.emitted.size(); ++t) {
      std::snprintf(buf, sizeof buf, "%zu,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%s\n", t, scene.area()[t], s.emitted[t].r,
                    s.emitted[t].g, s.emitted[t].b, s.reflected[t].r, s.reflected[t].g, s.reflected[t].b, lux(t).c_str());
      out += buf;
    }
    return out;
  }
  // Per element: its triangle, level and corners in the triangle's barycentric coordinates
  // (the weights of vertices 1 and 2; vertex 0's is 1 minus both), and both sides.
  std::string out =
      "element,triangle,level,area,corner0_w1,corner0_w2,corner1_w1,corner1_w2,corner2_w1,corner2_w2,"
      "emitted_r,emitted_g,emitted_b,reflected_r,reflected_g,reflected_b,reflected_back_r,reflected_back_g,reflected_back_b,"
      "illuminance_lux\n";
  for (std::size_t i = 0; i < s.elements->size(); ++i) {
    const Element& e = (*s.elements)[i];
    const auto c = element_corners(e);
    std::snprintf(
        buf, sizeof buf,
        "%zu,%u,%u,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%s\n", i,
        e.triangle, unsigned{e.level}, s.area[i], c[0][1], c[0][2], c[1][1], c[1][2], c[2][1], c[2][2], s.emitted[i].r,
        s.emitted[i].g, s.emitted[i].b, s.reflected[i].r, s.reflected[i].g, s.reflected[i].b, s.reflected_back[i].r,
        s.reflected_back[i].g, s.reflected_back[i].b, lux(i).c_str());
    out += buf;
  }
  return out;
}

namespace {

// Display colours: radiance over the brightest face's, through a 2.2 gamma.
std::array<int, 3> display(const scene::Color& L, double peak) {
  auto d = [peak](double v) {
    return peak > 0 ? static_cast<int>(std::lround(255 * std::pow(std::clamp(v / peak, 0.0, 1.0), 1 / 2.2))) : 0;
  };
  return {d(L.r), d(L.g), d(L.b)};
}

}  // namespace

std::string solution_ply(const Solution& s, const scene::Scene& scene) {
  double peak = 0;
  for (std::size_t t = 0; t < s.emitted.size(); ++t) peak = std::max(peak, (s.emitted[t] + s.reflected[t]).max());
  // The element mesh (a per-triangle solution's is the scene's triangles): per face its
  // radiance; per vertex the smooth (linear) reconstruction, with display colours, which
  // are what Blender and MeshLab show of a PLY.
  const SmoothRadiance smooth = smooth_radiance(s, scene);
  scene::FaceValues f;
  f.comment = s.per_triangle()
                  ? "qmcrad solution: radiance per face (emitted + reflected), and per vertex the area-weighted mean "
                    "of the faces that share it (same material and plane)"
                  : "qmcrad solution on its element mesh: radiance per element (emitted + reflected), and per vertex the "
                    "area-weighted mean of the elements that share it (same material and plane)";
  f.name = "radiance";
  for (std::size_t i = 0; i < s.emitted.size(); ++i) {
    const scene::Color L = s.emitted[i] + s.reflected[i];
    f.values.push_back(L);
    f.colors.push_back(display(L, peak));
  }
  std::vector<std::array<int, 3>> vertex_colors;
  vertex_colors.reserve(smooth.values.size());
  for (const scene::Color& L : smooth.values) vertex_colors.push_back(display(L, peak));
  return scene::ply_text(smooth.positions, smooth.corners, f, "vertex_radiance", smooth.values, vertex_colors);
}

namespace {

// The textured part of a solution's glTF: per textured diffuse material of the scene an
// unlit material of its texture (the export's material 0 is the plain one), the textures
// they use, and the texture coordinates at a point of a triangle (its map's transform
// applied, so the export needs no KHR_texture_transform).
class TexturedExport {
 public:
  TexturedExport(const scene::Scene& scene, scene::GltfExport& e) : scene_(scene), e_(e) {
    e_.materials.assign(1, scene::Material{});
    e_.materials[0].name = "radiance";
    material_.assign(scene.materials().size(), 0);
    std::map<std::uint32_t, std::uint32_t> texture;  // scene texture -> the export's
    for (std::size_t k = 0; k < scene.materials().size(); ++k) {
      const scene::Material& m = scene.materials()[k];
      if (!m.diffuse() || !m.reflectance_map) continue;
      const auto [at, fresh] = texture.try_emplace(m.reflectance_map->texture, static_cast<std::uint32_t>(e_.textures.size()));
      if (fresh) e_.textures.push_back(scene.textures()[m.reflectance_map->texture]);
      scene::Material u;
      u.name = m.name;
      u.reflectance_map = scene::TextureMap{at->second, 0, {1, 0, 0, 0, 1, 0}};
      material_[k] = static_cast<std::uint32_t>(e_.materials.size());
      e_.materials.push_back(u);
    }
  }
  // The export's material of scene triangle t: 0, or its textured one.
  std::uint32_t material(std::uint32_t t) const { return material_[scene_.triangle_material()[t]]; }
  scene::TexCoord coordinates(std::uint32_t t, const Barycentric& w) const {
    const scene::TextureMap& map = *scene_.material_of(t).reflectance_map;
    const auto& c = scene_.texcoords()[map.texcoord][t];
    return map.apply({w[0] * c[0][0] + w[1] * c[1][0] + w[2] * c[2][0], w[0] * c[0][1] + w[1] * c[1][1] + w[2] * c[2][1]});
  }

 private:
  const scene::Scene& scene_;
  scene::GltfExport& e_;
  std::vector<std::uint32_t> material_;  // per scene material
};

// Removes the vertices no triangle uses (a textured element's smooth-mesh corners, which
// it replaced by its own), keeping the order of the rest.
void drop_unused_vertices(scene::GltfExport& e) {
  constexpr std::uint32_t kUnused = 0xFFFFFFFFu;
  std::vector<std::uint32_t> remap(e.positions.size(), kUnused);
  for (const auto& t : e.triangles)
    for (std::uint32_t v : t) remap[v] = 0;
  std::uint32_t n = 0;
  for (std::size_t v = 0; v < remap.size(); ++v) {
    if (remap[v] == kUnused) continue;
    remap[v] = n;
    auto keep = [&](auto& values) {
      if (!values.empty()) values[n] = values[v];
    };
    keep(e.positions), keep(e.vertex_colors), keep(e.texcoords);
    for (auto& a : e.vertex_attributes) keep(a.second);
    ++n;
  }
  auto shrink = [&](auto& values) {
    if (!values.empty()) values.resize(n);
  };
  shrink(e.positions), shrink(e.vertex_colors), shrink(e.texcoords);
  for (auto& a : e.vertex_attributes) shrink(a.second);
  for (auto& t : e.triangles)
    for (std::uint32_t& v : t) v = remap[v];
}

// COLOR_0 must lie in [0, 1]: the radiance over the brightest non-emitting element's, so
// that every reflecting surface keeps its value and only emitters (and anything brighter
// than every reflector) clip at 1. On a textured element COLOR_0 is E / pi (the viewer
// multiplies it by the texture), so the scale covers those too.
double colour_scale(const Solution& s, const scene::Scene& scene, const std::vector<Element>& elements,
                    const std::vector<scene::Color>& E) {
  double scale = 0;
  for (std::size_t i = 0; i < s.emitted.size(); ++i) {
    if (s.emitted[i].max() != 0) continue;
    scale = std::max(scale, s.reflected[i].max());
    const scene::Material& m = scene.material_of(elements[i].triangle);
    if (m.reflectance_map && m.diffuse()) scale = std::max(scale, E[i].max() / std::numbers::pi);
  }
  return scale > 0 ? scale : 1;
}

// One-sided elements, then two-sided ones: the order the writer's primitives take.
std::vector<std::size_t> primitive_order(const scene::Scene& scene, const std::vector<Element>& elements) {
  std::vector<std::size_t> order;
  for (int pass = 0; pass < 2; ++pass)
    for (std::size_t i = 0; i < elements.size(); ++i)
      if (scene.is_two_sided(elements[i].triangle) == (pass == 1)) order.push_back(i);
  return order;
}

// The export's extras: what its values are, the colour scale, and the run that made it.
std::string solution_extras(const Solution& s, double scale, std::size_t clipped) {
  char fingerprint[20];
  std::snprintf(fingerprint, sizeof fingerprint, "%016llx", static_cast<unsigned long long>(s.fingerprint));
  nlohmann::json q = {
      {"format", 1},
      {"quantity", "radiance (emitted + reflected, front side), linear RGB, the scene's unit (W/(sr m^2))"},
      {"color_0", "min(1, radiance / color_scale) per vertex (the smooth reconstruction); _RADIANCE: the radiance"},
      {"color_scale", scale},
      {"color_0_clipped_vertices", clipped},
      {"paths", s.tallies.paths},
      {"sequence", s.settings.sequence},
      {"walk", termination_name(s.settings.termination)},
      {"scene_fingerprint", fingerprint},
      {"photometry", "Y = 0.2126 R + 0.7152 G + 0.0722 B (Rec.709, D65), 179 lm/W"},
      {"arrays_order", "per glTF triangle: the primitives in order, each one's triangles in order"}};
  return nlohmann::json{{"qmcrad", q}}.dump();
}

}  // namespace

scene::GltfExport solution_gltf(const Solution& s, const scene::Scene& scene) {
  const std::vector<scene::Color> E = irradiance(s);
  const SmoothRadiance smooth = smooth_radiance(s, scene, true, &E);
  const std::vector<Element> elements = elements_of(s);
  scene::GltfExport e;
  e.name = "qmcrad solution";
  e.generator = "qmcrad-preprocess";
  e.unlit = true;
  e.positions = smooth.positions;
  const double scale = colour_scale(s, scene, elements, E);
  std::size_t clipped = 0;
  auto colour = [&](const scene::Color& L) {
    const scene::Color c = (1 / scale) * L;
    if (c.max() > 1) ++clipped;
    return scene::Color{std::min(c.r, 1.0), std::min(c.g, 1.0), std::min(c.b, 1.0)};
  };
  for (const scene::Color& L : smooth.values) e.vertex_colors.push_back(colour(L));
  std::vector<scene::Color> vertex_radiance = smooth.values, vertex_irradiance = smooth.irradiance;
  e.cameras = scene.cameras();
  e.lights = scene.light_sources();
  scene::GltfExport::TriangleArray element{"element", 1, true, {}}, triangle{"triangle", 1, true, {}}, area{"area", 1, false, {}},
      radiance{"radiance", 3, false, {}}, irr{"irradiance", 3, false, {}}, lux{"illuminance_lux", 1, false, {}},
      mirror{"mirror", 1, true, {}};
  TexturedExport textured(scene, e);
  for (const std::size_t i : primitive_order(scene, elements)) {
    const std::uint32_t t = elements[i].triangle;
    e.triangle_material.push_back(textured.material(t));
    if (e.triangle_material.back() == 0) {
      e.triangles.push_back(smooth.corners[i]);
    } else {
      // Vertices of its own: texture coordinates jump where the smooth mesh shares a vertex
      // across a seam. COLOR_0 is the incident light E / pi (on the colour scale), which the
      // viewer multiplies by the texture: rho(x) E / pi.
      std::array<std::uint32_t, 3> own{};
      const std::array<Barycentric, 3> w = element_corners(elements[i]);
      for (std::size_t k = 0; k < 3; ++k) {
        const std::uint32_t v = smooth.corners[i][k];
        own[k] = static_cast<std::uint32_t>(e.positions.size());
        e.positions.push_back(smooth.positions[v]);
        e.vertex_colors.push_back(colour((1 / std::numbers::pi) * smooth.irradiance[v]));
        vertex_radiance.push_back(smooth.values[v]);
        vertex_irradiance.push_back(smooth.irradiance[v]);
        e.texcoords.resize(e.positions.size());
        e.texcoords.back() = textured.coordinates(t, w[k]);
      }
      e.triangles.push_back(own);
    }
    e.triangle_two_sided.push_back(scene.is_two_sided(t) ? 1 : 0);
    element.values.push_back(static_cast<double>(i));
    triangle.values.push_back(t);
    area.values.push_back(s.area[i]);
    const scene::Color L = s.emitted[i] + s.reflected[i];
    radiance.values.insert(radiance.values.end(), {L.r, L.g, L.b});
    irr.values.insert(irr.values.end(), {E[i].r, E[i].g, E[i].b});
    lux.values.push_back(illuminance_lux(E[i]));
    mirror.values.push_back(scene.material_of(t).diffuse() ? 0 : 1);
  }
  if (!e.texcoords.empty()) e.texcoords.resize(e.positions.size());
  e.vertex_attributes.emplace_back("_RADIANCE", std::move(vertex_radiance));
  e.vertex_attributes.emplace_back("_IRRADIANCE", std::move(vertex_irradiance));
  if (!e.textures.empty()) drop_unused_vertices(e);
  e.triangle_arrays = {element, triangle, area, radiance, irr, lux, mirror};
  e.extras = solution_extras(s, scale, clipped);
  return e;
}

}  // namespace qmcrad::solver
