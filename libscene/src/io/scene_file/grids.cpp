// [[grids]] and [[portals]] of a scene file (internal; tables.hpp): work planes, and the
// openings the sky is sampled through, over a named surface or a rectangle (grids.hpp,
// daylight.hpp).

#include "qmcrad/scene/grids.hpp"

#include <set>

#include "tables.hpp"

namespace qmcrad::scene::detail {

// [[grids]]: over a surface (surface, height) or a rectangle (corner, u, v: measured on
// the side of cross(u, v)); spacing (default EN 12464-1's) and band (default 0.5 m over a
// surface, 0 for a rectangle).
void read_grids(const toml::table& root, const std::string& path, Diagnostics& warnings, const Scene& geometry,
                SceneDescription& scene) {
  const toml::node* grids = root.get("grids");
  if (!grids) return;
  const toml::array* list = grids->as_array();
  if (!list) throw invalid(at(path, *grids), "grids must be an array of tables ([[grids]])");
  std::set<std::string> names;
  for (const toml::node& node : *list) {
    const toml::table& t = table(node, path, "[[grids]]");
    warn_unknown(t, {"name", "surface", "height", "corner", "u", "v", "spacing", "band", "df_target"}, path, "[[grids]]",
                 warnings);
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
    if (const toml::node* n = t.get("df_target")) {
      g.df_target = number(*n, path, "df_target");
      if (!(g.df_target > 0 && g.df_target <= 100))
        throw invalid(at(path, *n), "grid '" + g.name + "': df_target must be a daylight factor in (0, 100] %");
    }
    if (t.get("spacing") && !(g.spacing > 0))
      throw invalid(at(path, *t.get("spacing")), "grid '" + g.name + "': spacing must be > 0");
    if (on_surface) {
      grid_over_surface(geometry, text(*t.get("surface"), path, "surface"), g, where);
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

// [[portals]]: a named planar surface's bounding rectangle (surface: a window's glazing,
// say), or a rectangle (corner, u, v at right angles).
void read_portals(const toml::table& root, const std::string& path, Diagnostics& warnings, const Scene& geometry,
                  SceneDescription& scene) {
  const toml::node* portals = root.get("portals");
  if (!portals) return;
  const toml::array* list = portals->as_array();
  if (!list) throw invalid(at(path, *portals), "portals must be an array of tables ([[portals]])");
  for (const toml::node& node : *list) {
    const toml::table& t = table(node, path, "[[portals]]");
    warn_unknown(t, {"name", "surface", "corner", "u", "v"}, path, "[[portals]]", warnings);
    const Location where = at(path, node);
    Portal p;
    p.name = t.get("name") ? text(*t.get("name"), path, "name") : "portal" + std::to_string(scene.portals.size());
    p.where = where.str();
    const bool on_surface = t.get("surface") != nullptr;
    if (on_surface == (t.get("corner") || t.get("u") || t.get("v")))
      throw invalid(where, "portal '" + p.name + "' needs either a surface or a rectangle (corner, u, v), not both");
    if (on_surface) {
      Grid g;
      grid_over_surface(geometry, text(*t.get("surface"), path, "surface"), g, where, "portal '" + p.name + "'");
      p.corner = g.corner;
      p.u = g.u;
      p.v = g.v;
    } else {
      if (!t.get("corner") || !t.get("u") || !t.get("v")) throw invalid(where, "portal '" + p.name + "' needs corner, u and v");
      p.corner = vec3(*t.get("corner"), path, "corner");
      p.u = vec3(*t.get("u"), path, "u");
      p.v = vec3(*t.get("v"), path, "v");
    }
    scene.portals.push_back(std::move(p));
  }
}

}  // namespace qmcrad::scene::detail
