// A solution's exports (export.hpp): CSV, PLY and glTF.

#include "qmcrad/solver/export.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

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
      std::snprintf(buf, sizeof buf, "%zu,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%s\n", t, scene.area[t], s.emitted[t].r,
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

scene::GltfExport solution_gltf(const Solution& s, const scene::Scene& scene) {
  const std::vector<scene::Color> E = irradiance(s);
  const SmoothRadiance smooth = smooth_radiance(s, scene, true, &E);
  const std::vector<Element> elements = elements_of(s);
  scene::GltfExport e;
  e.name = "qmcrad solution";
  e.generator = "qmcrad-preprocess";
  e.unlit = true;
  e.positions = smooth.positions;
  // COLOR_0 must lie in [0, 1]: the radiance over the brightest non-emitting element's, so
  // that every reflecting surface keeps its value and only emitters (and anything
  // brighter than every reflector) clip at 1. _RADIANCE holds the radiance itself.
  double scale = 0;
  for (std::size_t i = 0; i < s.emitted.size(); ++i)
    if (s.emitted[i].max() == 0) scale = std::max(scale, s.reflected[i].max());
  if (!(scale > 0)) scale = 1;
  std::size_t clipped = 0;
  for (const scene::Color& L : smooth.values) {
    const scene::Color c = (1 / scale) * L;
    if (c.max() > 1) ++clipped;
    e.vertex_colors.push_back({std::min(c.r, 1.0), std::min(c.g, 1.0), std::min(c.b, 1.0)});
  }
  e.vertex_attributes.emplace_back("_RADIANCE", smooth.values);
  e.vertex_attributes.emplace_back("_IRRADIANCE", smooth.irradiance);
  e.cameras = scene.cameras;
  e.lights = scene.light_sources;
  // One-sided elements, then two-sided ones: the order the writer's primitives take.
  std::vector<std::size_t> order;
  for (int pass = 0; pass < 2; ++pass)
    for (std::size_t i = 0; i < elements.size(); ++i) {
      const std::uint32_t t = elements[i].triangle;
      const bool two = !scene.two_sided.empty() && scene.two_sided[t];
      if (two == (pass == 1)) order.push_back(i);
    }
  scene::GltfExport::TriangleArray element{"element", 1, true, {}}, triangle{"triangle", 1, true, {}}, area{"area", 1, false, {}},
      radiance{"radiance", 3, false, {}}, irr{"irradiance", 3, false, {}}, lux{"illuminance_lux", 1, false, {}},
      mirror{"mirror", 1, true, {}};
  for (std::size_t i : order) {
    const std::uint32_t t = elements[i].triangle;
    e.triangles.push_back(smooth.corners[i]);
    e.triangle_two_sided.push_back(!scene.two_sided.empty() && scene.two_sided[t] ? 1 : 0);
    element.values.push_back(static_cast<double>(i));
    triangle.values.push_back(t);
    area.values.push_back(s.area[i]);
    const scene::Color L = s.emitted[i] + s.reflected[i];
    radiance.values.insert(radiance.values.end(), {L.r, L.g, L.b});
    irr.values.insert(irr.values.end(), {E[i].r, E[i].g, E[i].b});
    lux.values.push_back(illuminance_lux(E[i]));
    mirror.values.push_back(scene.material_of(t).mirror ? 1 : 0);
  }
  e.triangle_arrays = {element, triangle, area, radiance, irr, lux, mirror};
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
  e.extras = nlohmann::json{{"qmcrad", q}}.dump();
  return e;
}

}  // namespace qmcrad::solver
