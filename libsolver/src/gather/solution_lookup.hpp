#pragma once
// What the gather pass reads of a solution at a hit (internal): the contract between the
// two passes. The particle pass leaves per surface (a triangle's side, or an element's) its
// reflected radiance L_A; a gather ray that lands on a diffuse surface reads it here:
//  - piecewise constant, per triangle side or per element (found from the hit's
//    barycentric coordinates, ElementMesh::locate);
//  - with smooth, linear across each element from the per-vertex reconstruction
//    (smooth_radiance: front sides; a back keeps its element's constant);
//  - on a textured surface, the texture's reflectance at the hit times the light incident
//    there, E / pi per surface (incident_light), so that the texture's detail finer than
//    the surfaces is kept.

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "qmcrad/scene/ray_caster.hpp"
#include "qmcrad/scene/scene.hpp"
#include "qmcrad/solver/elements.hpp"
#include "qmcrad/solver/solution.hpp"
#include "qmcrad/solver/surfaces.hpp"

namespace qmcrad::solver::detail {

class SolutionLookup {
 public:
  // smooth: the linear reconstruction (an element solution's, or a per-triangle one's as
  // whole elements). Throws std::invalid_argument for a solution of another scene. The
  // scene must outlive this.
  SolutionLookup(const scene::Scene& s, const Solution& sol, bool smooth);

  // E / pi of every surface from its tally (fronts are pieces, backs follow): the light a
  // textured surface reflects at a point times its reflectance there.
  static std::vector<scene::Color> incident_light(const Solution& sol, const SurfaceMap& map);

  // The reflected radiance at hit h, of diffuse reflectance rho there (its response): its
  // triangle side's, or its element's (piecewise constant, or linear across the element
  // with smooth); on a textured surface, rho times the incident light there.
  scene::Color reflected_at(const scene::Hit& h, const scene::Color& rho) const {
    if (textured_ && s_.material_of(h.triangle).reflectance_map) return rho * value_at(h, surface_incident_, vertex_incident_);
    return value_at(h, surface_radiance_, vertex_radiance_);
  }

  // The surface of hit h's triangle side (its tally: the triangles' sides numbering).
  std::uint32_t side_of(const scene::Hit& h) const { return triangle_sides_.surface(h.triangle, h.back_face); }

  // The piece (triangle, or element) hit h lands on, and whether on the back of a
  // two-sided one: where a solution's per-piece values (a sky basis's) are read.
  struct Piece {
    std::uint32_t index;
    bool back;
  };
  Piece piece_at(const scene::Hit& h) const {
    if (!elements_) return {h.triangle, h.back_face && triangle_sides_.has_back(h.triangle)};
    const std::uint32_t e = elements_->locate(h.triangle, {1 - h.u - h.v, h.u, h.v});
    return {e, h.back_face && element_sides_->has_back(e)};
  }

 private:
  // A per-surface value at a hit (per_vertex: its linear reconstruction on front sides).
  scene::Color value_at(const scene::Hit& h, const std::vector<scene::Color>& per_surface,
                        const std::vector<scene::Color>& per_vertex) const {
    if (!elements_) return per_surface[triangle_sides_.surface(h.triangle, h.back_face)];
    Barycentric w{1 - h.u - h.v, h.u, h.v};
    const std::uint32_t e = elements_->locate(h.triangle, w);
    if (h.back_face && element_sides_->has_back(e)) return per_surface[element_sides_->back(e)];
    if (corners_.empty()) return per_surface[e];
    // The hit's coordinates inside its element: the same descent locate made.
    for (unsigned l = 0; l < elements_->elements()[e].level; ++l) descend(w);
    const auto& c = corners_[e];
    return w[0] * per_vertex[c[0]] + w[1] * per_vertex[c[1]] + w[2] * per_vertex[c[2]];
  }

  const scene::Scene& s_;
  SurfaceMap triangle_sides_;
  std::vector<scene::Color> surface_radiance_;
  bool textured_ = false;                       // some diffuse reflectance is textured
  std::vector<scene::Color> surface_incident_;  // textured: E / pi per surface
  std::vector<scene::Color> vertex_incident_;   // and per vertex with smooth
  std::optional<ElementMesh> elements_;         // none: the values are per triangle side
  std::optional<SurfaceMap> element_sides_;     // the element mesh's sides
  std::vector<scene::Color> vertex_radiance_;
  std::vector<std::array<std::uint32_t, 3>> corners_;  // smooth: per element its vertices
};

}  // namespace qmcrad::solver::detail
