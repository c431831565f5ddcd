// [materials.NAME] of a scene file (internal; tables.hpp): definitions and overrides of
// materials by name, and the lights given in lumens.

#include <array>
#include <map>
#include <numbers>

#include "qmcrad/scene/photometry.hpp"

#include "tables.hpp"

namespace qmcrad::scene::detail {

// [materials.NAME]: definitions and overrides by name, each checked where its line is known.
std::map<std::string, Override> read_materials(const toml::table& root, const std::string& path, Diagnostics& warnings) {
  std::map<std::string, Override> overrides;
  if (const toml::node* mats = root.get("materials")) {
    for (auto&& [key, node] : table(*mats, path, "[materials]")) {
      const std::string name(key.str());
      const toml::table& t = table(node, path, "material '" + name + "'");
      warn_unknown(t, {"reflectance", "emission", "mirror", "lumens", "luminance", "transmittance", "ior"}, path,
                   "material '" + name + "'", warnings);
      Override o;
      o.where = at(path, node);
      o.material.name = name;
      if (const toml::node* n = t.get("mirror"))
        o.material.kind = boolean(*n, path, "mirror") ? MaterialKind::Mirror : MaterialKind::Diffuse;
      if (o.material.is_mirror()) o.material.reflectance = {1, 1, 1};
      // Glass: a transmittance at normal incidence (a number or per channel), and an index.
      if (const toml::node* n = t.get("transmittance")) {
        if (o.material.is_mirror())
          throw invalid(at(path, *n), "material '" + name + "' is a mirror: give it a transmittance and no mirror for glass");
        o.material.kind = MaterialKind::Glass;
        o.material.transmittance = color(*n, path, "transmittance");
        o.material.reflectance = {};
        if (const toml::node* r = t.get("reflectance"))
          throw invalid(at(path, *r),
                        "material '" + name + "' is glass: its reflectance follows from its transmittance and ior, not given");
      }
      if (const toml::node* n = t.get("ior")) {
        if (!o.material.is_glass()) throw invalid(at(path, *n), "material '" + name + "': ior is glass's (give a transmittance)");
        o.material.ior = number(*n, path, "ior");
      }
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
        if (!o.material.diffuse())
          throw invalid(at(path, n), "material '" + name + "' is " + std::string(material_kind_name(o.material.kind)) +
                                         ": only diffuse surfaces emit");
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
      SceneDescription probe;
      probe.source = o.where.str();
      probe.materials = {o.material};
      probe.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
      probe.triangles = {{0, 1, 2}};
      probe.triangle_material = {0};
      try {
        (void)Scene(probe);
      } catch (const SceneError& e) {
        throw invalid(o.where, std::string(e.what()).substr(probe.source.size() + 2));
      }
      overrides[name] = o;
    }
  }

  return overrides;
}

// Lights given in lumens: each light (a connected patch of the material's faces: they
// share a vertex position) gets the radiance that gives that flux over its emitting area
// (both sides of two-sided faces): Phi = 179 lm/W x pi x L_Y x area. Lights of other areas
// get copies of the material (same name) with their own radiance.
void set_lumens(const Scene& geometry, SceneDescription& scene, const std::map<std::string, Override>& overrides) {
  for (const auto& [name, o] : overrides) {
    if (!o.lumens) continue;
    const std::size_t materials = scene.materials.size();
    for (std::size_t k = 0; k < materials; ++k) {
      if (scene.materials[k].name != name) continue;
      std::vector<std::uint32_t> tris;
      for (std::uint32_t t = 0; t < geometry.triangle_count(); ++t)
        if (geometry.triangle_material()[t] == k) tris.push_back(t);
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
          const Vec3 p = geometry.vertex(tris[i], c);
          const auto [it, fresh] = first.emplace(std::array<double, 3>{p.x, p.y, p.z}, i);
          if (!fresh) parent[find(i)] = find(it->second);
        }
      std::map<std::uint32_t, double> area;  // per light (its root): emitting area
      for (std::uint32_t i = 0; i < tris.size(); ++i)
        area[find(i)] += geometry.area()[tris[i]] * (geometry.is_two_sided(tris[i]) ? 2 : 1);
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
    }
  }
}

}  // namespace qmcrad::scene::detail
