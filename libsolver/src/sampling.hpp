#pragma once
// Sampling helpers shared by the particle and gather passes (internal).

#include <algorithm>
#include <cmath>

#include "qmcrad/scene/scene.hpp"

namespace qmcrad::solver::detail {

using scene::Vec3;

// An orthonormal frame about unit n (Duff et al. 2017, "Building an orthonormal basis, revisited").
inline void frame(Vec3 n, Vec3& t, Vec3& b) {
  const double sign = std::copysign(1.0, n.z);
  const double a = -1.0 / (sign + n.z);
  const double c = n.x * n.y * a;
  t = {1.0 + sign * n.x * n.x * a, sign * c, -sign * n.x};
  b = {c, sign + n.y * n.y * a, -n.y};
}

// A cosine-distributed direction about n: theta = arcsin(sqrt(u1)), phi = 2 pi u2.
inline Vec3 cosine_direction(Vec3 n, double u1, double u2) {
  Vec3 t, b;
  frame(n, t, b);
  const double sin_theta = std::sqrt(u1), cos_theta = std::sqrt(std::max(0.0, 1.0 - u1));
  const double phi = 6.283185307179586 * u2;
  return (sin_theta * std::cos(phi)) * t + (sin_theta * std::sin(phi)) * b + cos_theta * n;
}

// Moves p (on triangle t) 2 epsilon towards the triangle's centroid (at most a quarter of
// the way). A point near an edge lies within float rounding of the neighbouring faces'
// planes, where a ray handed to Embree (in float) may start behind them and leave the
// room; 2 epsilon (2e-6 of the scene's size) is 30 times that rounding. The band not
// sampled is 2e-6 of the scene's size wide: a bias far below any estimate's noise.
inline Vec3 inset(const scene::Scene& s, std::uint32_t t, Vec3 p, double epsilon) {
  const Vec3 centroid = (1.0 / 3.0) * (s.vertex(t, 0) + s.vertex(t, 1) + s.vertex(t, 2));
  const double to_centre = scene::length(centroid - p);
  return to_centre > 0 ? p + (std::min(2 * epsilon, 0.25 * to_centre) / to_centre) * (centroid - p) : p;
}

inline Vec3 reflect(Vec3 d, Vec3 n) { return d - (2 * scene::dot(d, n)) * n; }

}  // namespace qmcrad::solver::detail
