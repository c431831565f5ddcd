#pragma once
// The Goniometric emitter kind (internal; emitters.hpp dispatches to it): a light source
// at a position with a photometric file's table (scene::PhotometricTable): the intensity
// towards (C, gamma) is the light's intensity (W/sr per cd) times the table's bilinear
// interpolation, gamma and C the polar angles about the table's axes
// (scene::photometric_frame: for type C gamma from the light's direction, the nadir, C
// from its c0 half-plane, C = 90 along cross(-direction, c0); types B and A about theirs).
//  - A particle's direction is drawn exactly in proportion to that intensity, so every
//    particle of the light carries the same power and the tallies stay exact: a table cell
//    (C and gamma intervals) in proportion to its exact integral, then gamma from the
//    cell's marginal density (the C-mean of the bilinear function, linear in gamma, times
//    sin gamma) by inverting its closed-form cumulative (Newton's method, bisection as the
//    safeguard), then C from the conditional density, linear in C (a quadratic, solved in
//    the stable form). Sines and cosines are sincos_2pi's: the same bits on every machine.
//  - At x it is a delta light like a point (punctual.hpp), of intensity I(C, gamma) / d^2.
//  - Its power is the light's intensity times the table's integral, computed here with
//    the same portable sines as the sampling (scene::table_flux is the same sum with
//    libm's).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "qmcrad/scene/scene.hpp"
#include "qmcrad/solver/emitters.hpp"

#include "../cumulative_table.hpp"
#include "../sampling.hpp"
#include "emission.hpp"
#include "punctual.hpp"

namespace qmcrad::solver::detail {

class GoniometricLight {
 public:
  static constexpr EmitterType kType = EmitterType::DeltaPosition;

  GoniometricLight() = default;
  explicit GoniometricLight(const scene::Light& l) : t_(l.table.get()) {
    const std::size_t ng = t_->gamma.size();
    double sum = 0;
    for (std::size_t i = 0; i + 1 < t_->c.size(); ++i)
      for (std::size_t j = 0; j + 1 < ng; ++j) {
        cdf_.push_back(sum += (t_->c[i + 1] - t_->c[i]) * kDegree * cumulative(i, j, rad(t_->gamma[j + 1])));
      }
    frame_ = scene::photometric_frame(l);
  }

  // The table's integral over the sphere (cd sr = lm per unit of the light's intensity).
  double total() const { return cdf_.empty() ? 0.0 : cdf_.back(); }

  // A particle's direction from u0 (the cell), u2 (gamma) and u3 (C).
  scene::Vec3 direction(const scene::Light&, double u0, double u2, double u3) const {
    const std::size_t ng = t_->gamma.size(), cells_per_plane = ng - 1;
    const std::size_t k = pick_interval(cdf_, u0).index;
    const std::size_t i = k / cells_per_plane, j = k % cells_per_plane;
    const double gamma = sample_gamma(i, j, u2);
    // C given gamma: f(s) = A (1 - s) + B s over the cell's C interval; its cumulative
    // (A s + (B - A) s^2 / 2) / ((A + B) / 2) = u3, solved as s = u3 (A + B) / (A + sqrt(A^2 + u3 (B^2 - A^2))).
    const double w = (gamma - rad(t_->gamma[j])) / (rad(t_->gamma[j + 1]) - rad(t_->gamma[j]));
    const double A = lerp(value(i, j), value(i, j + 1), w), B = lerp(value(i + 1, j), value(i + 1, j + 1), w);
    const double den = A + std::sqrt(std::max(0.0, A * A + u3 * (B * B - A * A)));
    const double s = den > 0 ? std::clamp(u3 * (A + B) / den, 0.0, 1.0) : u3;
    const double c = t_->c[i] + s * (t_->c[i + 1] - t_->c[i]);
    double sg = 0, cg = 0, sc = 0, cc = 0;
    sincos_2pi(gamma / (2 * std::numbers::pi), sg, cg);
    sincos_2pi(c / 360, sc, cc);
    return normalized(cg * frame_.pole + (sg * cc) * frame_.zero + (sg * sc) * frame_.ninety);
  }

  // The table's candela towards x from the light.
  double candela_towards(const scene::Light& l, scene::Vec3 x) const {
    const scene::Vec3 v = x - l.position;
    const double along = scene::dot(v, frame_.pole);
    const double across0 = scene::dot(v, frame_.zero), across90 = scene::dot(v, frame_.ninety);
    const double gamma = std::atan2(std::hypot(across0, across90), along) / kDegree;
    double c = std::atan2(across90, across0) / kDegree;
    if (c < 0) c += 360;
    return t_->candela_at(c, gamma);
  }

  bool illuminates(const scene::Light& l, scene::Vec3 x) const { return candela_towards(l, x) > 0; }

  Incident incident(const scene::Light& l, scene::Vec3 x) const {
    return from_position(l.position, candela_towards(l, x) * l.intensity, x);
  }

  double unoccluded(const scene::Light& l, scene::Vec3 x, scene::Vec3 n) const {
    const Incident in = incident(l, x);
    return in.valid ? in.radiance.sum() * std::max(0.0, scene::dot(n, in.direction)) : 0.0;
  }

 private:
  static constexpr double kDegree = std::numbers::pi / 180;
  static double rad(double deg) { return deg * kDegree; }
  static double lerp(double a, double b, double w) { return a + w * (b - a); }
  double value(std::size_t i, std::size_t j) const { return t_->candela[i * t_->gamma.size() + j]; }

  // The integral over [a, x] (radians; a = gamma_j, b = gamma_j+1) of the cell's C-mean
  // g(y) = g0 + (g1 - g0) (y - a) / (b - a) times sin y: g0 cos a - g(x) cos x + slope (sin x - sin a).
  double cumulative(std::size_t i, std::size_t j, double x) const {
    const double a = rad(t_->gamma[j]), b = rad(t_->gamma[j + 1]);
    const double g0 = 0.5 * (value(i, j) + value(i + 1, j)), g1 = 0.5 * (value(i, j + 1) + value(i + 1, j + 1));
    const double slope = (g1 - g0) / (b - a);
    double sa = 0, ca = 0, sx = 0, cx = 0;
    sincos_2pi(a / (2 * std::numbers::pi), sa, ca);
    sincos_2pi(x / (2 * std::numbers::pi), sx, cx);
    return g0 * ca - (g0 + slope * (x - a)) * cx + slope * (sx - sa);
  }
  // The gamma (radians) in cell (i, j) where the cumulative reaches u of the cell's: the
  // cumulative rises (its derivative g(y) sin y >= 0), so Newton's step is kept inside the
  // bracket that bisection narrows, and stops when it no longer moves.
  double sample_gamma(std::size_t i, std::size_t j, double u) const {
    const double a = rad(t_->gamma[j]), b = rad(t_->gamma[j + 1]);
    const double target = u * cumulative(i, j, b);
    const double g0 = 0.5 * (value(i, j) + value(i + 1, j)), g1 = 0.5 * (value(i, j + 1) + value(i + 1, j + 1));
    double lo = a, hi = b, x = a + u * (b - a);
    for (int k = 0; k < 100; ++k) {
      const double f = cumulative(i, j, x) - target;
      if (f > 0)
        hi = x;
      else
        lo = x;
      double sx = 0, cx = 0;
      sincos_2pi(x / (2 * std::numbers::pi), sx, cx);
      const double slope = lerp(g0, g1, (x - a) / (b - a)) * sx;
      double next = slope > 0 ? x - f / slope : 0.5 * (lo + hi);
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      if (next == x || hi - lo <= 4e-16 * b) return next;
      x = next;
    }
    return x;
  }

  const scene::PhotometricTable* t_ = nullptr;
  std::vector<double> cdf_;  // per cell (i C-interval, j gamma-interval; i (ng - 1) + j), cumulative integrals
  scene::PolarFrame frame_{};
};

}  // namespace qmcrad::solver::detail
