#include "qmcrad/scene/grids.hpp"

#include <algorithm>
#include <cmath>

#include "qmcrad/scene/scene.hpp"
#include "text.hpp"

namespace qmcrad::scene {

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
