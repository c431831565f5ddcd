#include "solution_lookup.hpp"

#include <algorithm>
#include <numbers>
#include <stdexcept>
#include <utility>

namespace qmcrad::solver::detail {

using scene::Color;

SolutionLookup::SolutionLookup(const scene::Scene& s, const Solution& sol, bool smooth) : s_(s), triangle_sides_(s) {
  if (sol.triangle_count() != s.triangle_count()) throw std::invalid_argument("the solution is of another scene");
  textured_ = std::any_of(s.materials().begin(), s.materials().end(),
                          [](const scene::Material& m) { return m.diffuse() && m.reflectance_map; });
  if (sol.per_triangle() && !smooth) {
    surface_radiance_.assign(triangle_sides_.size(), {});
    for (std::uint32_t t = 0; t < s.triangle_count(); ++t) {
      surface_radiance_[t] = sol.reflected[t];
      if (triangle_sides_.has_back(t)) surface_radiance_[triangle_sides_.back(t)] = sol.reflected_back[t];
    }
    if (textured_) surface_incident_ = incident_light(sol, triangle_sides_);
    return;
  }
  // Per element (a per-triangle solution's triangles are whole elements): fronts are
  // elements, backs follow (SurfaceMap).
  elements_.emplace(elements_of(sol), s.triangle_count());
  element_sides_.emplace(s, *elements_);
  surface_radiance_ = sol.reflected;
  surface_radiance_.resize(element_sides_->size());
  for (std::uint32_t i = 0; i < element_sides_->pieces(); ++i)
    if (element_sides_->has_back(i)) surface_radiance_[element_sides_->back(i)] = sol.reflected_back[i];
  if (textured_) surface_incident_ = incident_light(sol, *element_sides_);
  if (!smooth) return;
  // The linear reconstruction of the reflected radiance (front sides): per vertex the
  // area-weighted mean of the elements sharing it (smooth_radiance, on L_A alone), and the
  // same of the incident light a texture multiplies.
  std::vector<Color> fronts;
  if (textured_)
    fronts.assign(surface_incident_.begin(), surface_incident_.begin() + static_cast<std::ptrdiff_t>(element_sides_->pieces()));
  SmoothRadiance sm = smooth_radiance(sol, s, false, textured_ ? &fronts : nullptr);
  vertex_radiance_ = std::move(sm.values);
  vertex_incident_ = std::move(sm.irradiance);
  corners_ = std::move(sm.corners);
}

std::vector<Color> SolutionLookup::incident_light(const Solution& sol, const SurfaceMap& map) {
  std::vector<Color> out(map.size());
  for (std::uint32_t i = 0; i < map.pieces(); ++i) {
    if (sol.mirror[i] || !(sol.area[i] > 0)) continue;
    const double k = 1.0 / (std::numbers::pi * sol.area[i]);
    for (const std::uint32_t u : {i, map.back(i)})
      out[u] = k * Color{incoming_power(sol, u, 0), incoming_power(sol, u, 1), incoming_power(sol, u, 2)};
  }
  return out;
}

}  // namespace qmcrad::solver::detail
