#pragma once
// The samplers of the particle and gather passes, by name (internal): frames and cosine
// directions, points on triangles, directions in a triangle's solid angle, stratified pairs.

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "qmcrad/qmc/bits.hpp"
#include "qmcrad/qmc/radical_inverse.hpp"
#include "qmcrad/qmc/scramble.hpp"
#include "qmcrad/qmc/sequence.hpp"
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

// (sin 2 pi u, cos 2 pi u) for u in [0, 1), within about 1 ulp, by the same operations on
// every machine: libm's sincos is chosen per CPU (an FMA variant or not), and its last
// bits with it, so a walk's directions, amplified over its bounces, would differ between
// machines. u is reduced exactly to the nearest quarter turn q/4 (|u - q/4| <= 1/8,
// Sterbenz), then r = 2 pi (u - q/4) in [-pi/4, pi/4] goes through Taylor polynomials to
// r^15 and r^16, whose first terms left out are below 5e-17 there.
inline void sincos_2pi(double u, double& sin_out, double& cos_out) {
  const double q = std::floor(4 * u + 0.5);
  const double r = 6.283185307179586 * (u - 0.25 * q);
  const double r2 = r * r;
  const double sr =
      r * (1 + r2 * (-1.0 / 6 + r2 * (1.0 / 120 + r2 * (-1.0 / 5040 + r2 * (1.0 / 362880 + r2 * (-1.0 / 39916800 +
          r2 * (1.0 / 6227020800 + r2 * (-1.0 / 1307674368000))))))));
  const double cr =
      1 + r2 * (-0.5 + r2 * (1.0 / 24 + r2 * (-1.0 / 720 + r2 * (1.0 / 40320 + r2 * (-1.0 / 3628800 +
          r2 * (1.0 / 479001600 + r2 * (-1.0 / 87178291200 + r2 * (1.0 / 20922789888000))))))));
  switch (static_cast<int>(q) & 3) {
    case 0: sin_out = sr, cos_out = cr; break;
    case 1: sin_out = cr, cos_out = -sr; break;
    case 2: sin_out = -sr, cos_out = -cr; break;
    default: sin_out = -cr, cos_out = sr; break;
  }
}

// A cosine-distributed direction about n: theta = arcsin(sqrt(u1)), phi = 2 pi u2.
inline Vec3 cosine_direction(Vec3 n, double u1, double u2) {
  Vec3 t, b;
  frame(n, t, b);
  const double sin_theta = std::sqrt(u1), cos_theta = std::sqrt(std::max(0.0, 1.0 - u1));
  double sp, cp;
  sincos_2pi(u2, sp, cp);
  return (sin_theta * cp) * t + (sin_theta * sp) * b + cos_theta * n;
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

inline Vec3 normalized(Vec3 v) { return (1 / scene::length(v)) * v; }

// A uniform point on triangle (A, B, C) from (u1, u2) in [0, 1)^2: barycentric
// (1 - sqrt(u1), sqrt(u1) (1 - u2), sqrt(u1) u2).
inline Vec3 uniform_triangle_point(Vec3 A, Vec3 B, Vec3 C, double u1, double u2) {
  const double s = std::sqrt(u1);
  return (1 - s) * A + (s * (1 - u2)) * B + (s * u2) * C;
}

// Directions towards the triangle (A, B, C) seen from x, uniform in the solid angle it
// subtends (Arvo 1995, "Stratified sampling of spherical triangles"), from (u1, u2):
// u1 chooses the area of a sub-triangle, u2 the point along its far edge. The set-up
// (the spherical triangle's vertices and angles) depends on x only, so that the N samples
// of a light from one point share it. omega is the solid angle; valid is false for a
// degenerate or tiny spherical triangle (omega <= 1e-7, a far light, where the formulas
// lose their digits): sample the area instead.
struct SphericalTriangle {
  Vec3 a, b, c_perp;  // unit vertices a, b; the unit part of c orthogonal to a
  double alpha, cos_alpha, sin_alpha, dot_ab, omega;
  bool valid;
};

inline SphericalTriangle spherical_triangle(Vec3 x, Vec3 A, Vec3 B, Vec3 C) {
  constexpr double kPi = 3.14159265358979323846;
  SphericalTriangle t{};
  t.a = normalized(A - x);
  t.b = normalized(B - x);
  const Vec3 cc = normalized(C - x);
  const Vec3 nab = normalized(scene::cross(t.a, t.b)), nac = normalized(scene::cross(t.a, cc)), nbc = normalized(scene::cross(t.b, cc));
  // The spherical triangle's angles at a, b and c; its area is their excess over pi.
  t.alpha = std::acos(std::clamp(scene::dot(nab, nac), -1.0, 1.0));
  const double beta = std::acos(std::clamp(-scene::dot(nab, nbc), -1.0, 1.0));
  const double gamma = std::acos(std::clamp(scene::dot(nac, nbc), -1.0, 1.0));
  t.omega = t.alpha + beta + gamma - kPi;
  t.valid = std::isfinite(t.omega) && t.omega > 1e-7;
  if (!t.valid) return t;
  t.cos_alpha = std::cos(t.alpha);
  t.sin_alpha = std::sin(t.alpha);
  t.dot_ab = scene::dot(t.a, t.b);
  t.c_perp = normalized(cc - scene::dot(cc, t.a) * t.a);
  return t;
}

// The direction for (u1, u2) of a valid spherical triangle: the sub-triangle (a, b, c_hat)
// of area u1 omega, then a point between b and c_hat.
inline Vec3 spherical_triangle_sample(const SphericalTriangle& t, double u1, double u2) {
  const double omega_hat = u1 * t.omega;
  const double sn = std::sin(omega_hat - t.alpha), cs = std::cos(omega_hat - t.alpha);
  const double uu = cs - t.cos_alpha, vv = sn + t.sin_alpha * t.dot_ab;
  const double q = std::clamp(((vv * cs - uu * sn) * t.cos_alpha - vv) / ((vv * sn + uu * cs) * t.sin_alpha), -1.0, 1.0);
  const Vec3 c_hat = q * t.a + std::sqrt(std::max(0.0, 1 - q * q)) * t.c_perp;
  const double z = 1 - u2 * (1 - scene::dot(c_hat, t.b));
  return z * t.b + std::sqrt(std::max(0.0, 1 - z * z)) * normalized(c_hat - scene::dot(c_hat, t.b) * t.b);
}

// The position in the pixel square of eye sample j (eq. 10): the paper's Halton (2, 3)
// points. Extensible: a pixel given more samples keeps its first ones, which is what an
// adaptive pixel sampler needs. A pixel sampler of another kind is a function beside it.
inline std::array<double, 2> halton_pixel_offset(std::uint32_t j) {
  return {qmc::radical_inverse(2, j), qmc::radical_inverse(3, j)};
}

// Points of the first two Sobol dimensions (a (0,2)-sequence), Owen-scrambled by a key
// pair: the stratified 2-D samples of the gather pass (light samples, gather directions).
class ScrambledSobolPairs {
 public:
  ScrambledSobolPairs() : c0_(qmc::sobol_columns(0)), c1_(qmc::sobol_columns(1)) {}
  std::pair<double, double> operator()(std::uint64_t i, std::uint64_t k0, std::uint64_t k1) const {
    std::uint64_t b0 = 0, b1 = 0;
    for (std::uint64_t rest = i; rest; rest &= rest - 1) {
      const int bit = std::countr_zero(rest);
      b0 ^= c0_[static_cast<std::size_t>(bit)];
      b1 ^= c1_[static_cast<std::size_t>(bit)];
    }
    return {qmc::fixed_to_double(qmc::owen_scramble_base2(b0, k0)), qmc::fixed_to_double(qmc::owen_scramble_base2(b1, k1))};
  }

 private:
  std::vector<std::uint64_t> c0_, c1_;
};

}  // namespace qmcrad::solver::detail
