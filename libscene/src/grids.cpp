#include "qmcrad/scene/grids.hpp"

#include <algorithm>
#include <cmath>

#include "qmcrad/scene/scene.hpp"

#include "text.hpp"

namespace qmcrad::scene {

using detail::invalid;

double en12464_spacing(double d) { return std::min(10.0, 0.2 * std::pow(5.0, std::log10(std::max(d, 1e-9)))); }

namespace {

// Whether the foot of x on the plane (normal n) lies in triangle t (projected along n),
// edges included to within rounding.
bool over_triangle(const Scene& s, std::uint32_t t, Vec3 x, Vec3 n) {
  const Vec3 a = s.vertex(t, 0), b = s.vertex(t, 1), c = s.vertex(t, 2);
  const Vec3 p = x - dot(x - a, n) * n;
  const double area = dot(cross(b - a, c - a), n);
  if (!(std::abs(area) > 0)) return false;
  const double w0 = dot(cross(b - p, c - p), n) / area, w1 = dot(cross(c - p, a - p), n) / area;
  const double w2 = 1 - w0 - w1, tol = -1e-9;
  return w0 >= tol && w1 >= tol && w2 >= tol;
}

}  // namespace

void grid_over_surface(const Scene& scene, const std::string& surface, Grid& g, const Location& where, const std::string& who) {
  const std::string label = who.empty() ? "grid '" + g.name + "'" : who;
  const auto named = std::find(scene.surface_names().begin(), scene.surface_names().end(), surface);
  if (named == scene.surface_names().end())
    throw invalid(where, label + ": no surface named '" + surface + "' (the mesh files' groups and nodes)");
  const auto k = static_cast<std::uint32_t>(named - scene.surface_names().begin());
  Vec3 n{};
  for (std::uint32_t t = 0; t < scene.triangle_count(); ++t)
    if (scene.triangle_surface()[t] == k && scene.area()[t] > 0) {
      if (g.over.empty()) n = scene.normal()[t];
      if (dot(scene.normal()[t], n) < 1 - 1e-6)
        throw invalid(where, label + ": surface '" + surface + "' is not planar (give a rectangle: corner, u, v)");
      g.over.push_back(t);
    }
  if (g.over.empty()) throw invalid(where, label + ": surface '" + surface + "' has no area");
  const Vec3 axis = std::abs(n.x) > 0.9 ? Vec3{0, 0, 1} : Vec3{1, 0, 0};
  const Vec3 eu = (1 / length(axis - dot(axis, n) * n)) * (axis - dot(axis, n) * n), ev = cross(n, eu);
  double lo_u = HUGE_VAL, hi_u = -HUGE_VAL, lo_v = HUGE_VAL, hi_v = -HUGE_VAL;
  const Vec3 origin = scene.vertex(g.over[0], 0);
  for (const std::uint32_t t : g.over)
    for (int c = 0; c < 3; ++c) {
      const Vec3 d = scene.vertex(t, c) - origin;
      lo_u = std::min(lo_u, dot(d, eu)), hi_u = std::max(hi_u, dot(d, eu));
      lo_v = std::min(lo_v, dot(d, ev)), hi_v = std::max(hi_v, dot(d, ev));
    }
  g.corner = origin + lo_u * eu + lo_v * ev;
  g.u = (hi_u - lo_u) * eu;
  g.v = (hi_v - lo_v) * ev;
}

GridPoints grid_cells(const Grid& g) {
  const double lu = length(g.u), lv = length(g.v);
  const Vec3 normal = cross(g.u, g.v);
  if (!(lu > 0 && lv > 0 && length(normal) > 1e-12 * lu * lv) || !is_finite(g.corner) || !std::isfinite(lu * lv))
    throw detail::invalid({g.where, 0}, "grid '" + g.name + "': its rectangle is degenerate (u and v must span a plane)");
  const double wu = lu - 2 * g.band, wv = lv - 2 * g.band;
  if (!(wu > 0 && wv > 0))
    throw detail::invalid({g.where, 0}, "grid '" + g.name + "': the band of " + std::to_string(g.band) +
                                            " m leaves nothing of its " + std::to_string(lu) + " x " + std::to_string(lv) + " m");
  const double p = g.spacing > 0 ? g.spacing : en12464_spacing(std::max(wu, wv));
  // At least one cell a side; cells of at most p, equal along each side.
  const double cu = std::max(1.0, std::ceil(wu / p - 1e-9)), cv = std::max(1.0, std::ceil(wv / p - 1e-9));
  if (!(cu * cv <= static_cast<double>(kMaxGridCells)))
    throw detail::invalid({g.where, 0}, "grid '" + g.name + "': a spacing of " + std::to_string(p) + " m makes " +
                                            std::to_string(cu * cv) + " cells, more than " + std::to_string(kMaxGridCells));
  GridPoints out;
  out.nu = static_cast<std::uint32_t>(cu);
  out.nv = static_cast<std::uint32_t>(cv);
  out.spacing_u = wu / out.nu;
  out.spacing_v = wv / out.nv;
  return out;
}

GridPoints grid_points(const Scene& s, const Grid& g) {
  GridPoints out = grid_cells(g);
  const Vec3 normal = cross(g.u, g.v);
  const Vec3 n = (1 / length(normal)) * normal, eu = (1 / length(g.u)) * g.u, ev = (1 / length(g.v)) * g.v;
  for (std::uint32_t j = 0; j < out.nv; ++j)
    for (std::uint32_t i = 0; i < out.nu; ++i) {
      const Vec3 x = g.corner + (g.band + (i + 0.5) * out.spacing_u) * eu + (g.band + (j + 0.5) * out.spacing_v) * ev;
      if (!g.over.empty() &&
          std::none_of(g.over.begin(), g.over.end(), [&](std::uint32_t t) { return over_triangle(s, t, x, n); }))
        continue;
      out.points.push_back({x, n, i, j});
    }
  return out;
}

}  // namespace qmcrad::scene
