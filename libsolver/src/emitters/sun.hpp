#pragma once
// The Sun emitter kind (internal; emitters.hpp dispatches to it): a disc of uniform
// radiance L (scene::sun_radiance: its direct normal irradiance E over pi sin^2 r) of
// angular radius r about the direction towards the sun, -l.direction; its solid angle
// 2 pi (1 - cos r). No limb darkening: the disc is what planners' sun is.
//  - Particles: w uniform in solid angle over the disc (cos t uniform in [cos r, 1]), from
//    the scene's bounding disc at right angles to w, moved 2 R towards it, travelling -w:
//    power pi R^2 L times the solid angle (equal power: the radiance is uniform).
//  - Gather: the same directions; L, and 1 / pdf the solid angle; the shadow ray runs out
//    of the sphere: penumbrae of 0.53 degrees.
//  - A ray that leaves the scene inside the disc sees L.
//  - Unoccluded contribution at normal n, the angle q from the sun: pi L sin^2 r cos q, E cos
//    q, where the disc lies above the plane (q <= pi / 2 - r); else the integral over the
//    disc's part above it, the azimuth's in closed form for each polar angle of the disc
//    and 64 midpoints over that angle (the band where the plane cuts the disc is 0.53
//    degrees wide: within 1e-4 of its light there).

#include <algorithm>
#include <cmath>
#include <numbers>

#include "qmcrad/scene/scene.hpp"
#include "qmcrad/solver/emitters.hpp"

#include "../sampling.hpp"
#include "emission.hpp"
#include "punctual.hpp"
#include "sky.hpp"

namespace qmcrad::solver::detail {

struct SunLights {
  static constexpr EmitterType kType = EmitterType::Infinite;

  static double solid_angle(const scene::Light& l) { return 2 * std::numbers::pi * (1 - std::cos(l.angular_radius)); }

  static scene::Color power(const scene::Scene& s, const scene::Light& l) {
    const double R = DirectionalLights::radius(s);
    return (std::numbers::pi * R * R * solid_angle(l)) * scene::sun_radiance(l);
  }

  // A direction in the disc, uniform in solid angle, from (u, v).
  static scene::Vec3 direction(const scene::Light& l, double u, double v) {
    const double cos_t = 1 - u * (1 - std::cos(l.angular_radius)), sin_t = std::sqrt(std::max(0.0, 1 - cos_t * cos_t));
    double sp = 0, cp = 0;
    sincos_2pi(v, sp, cp);
    const scene::Vec3 axis = -1.0 * l.direction;
    scene::Vec3 t, b;
    frame(axis, t, b);
    return normalized(cos_t * axis + (sin_t * cp) * t + (sin_t * sp) * b);
  }

  static Emission emit(const scene::Scene& s, const scene::Light& l, double u0, double u1, double u2, double u3) {
    return from_outside(s, direction(l, u2, u3), u0, u1);
  }

  static Incident incident(const scene::Scene& s, const scene::Light& l, scene::Vec3 x, scene::Vec3 n, double u1, double u2) {
    return from_outside_at(s, x, n, direction(l, u1, u2), scene::sun_radiance(l), solid_angle(l));
  }

  static scene::Color radiance(const scene::Light& l, scene::Vec3 w) {
    return -scene::dot(w, l.direction) >= std::cos(l.angular_radius) ? scene::sun_radiance(l) : scene::Color{};
  }

  static double unoccluded(const scene::Light& l, scene::Vec3 n) {
    const double r = l.angular_radius, L = scene::sun_radiance(l).sum();
    const double cq = std::clamp(-scene::dot(n, l.direction), -1.0, 1.0), q = std::acos(cq);
    if (q <= std::numbers::pi / 2 - r) return std::numbers::pi * L * std::sin(r) * std::sin(r) * cq;
    if (q >= std::numbers::pi / 2 + r) return 0;
    // In the disc's frame, w . n = A cos p + B with A = sin q sin t, B = cos q cos t; the
    // integral of its positive part over p in [0, 2 pi] is 2 (B acos(-B / A) + sqrt(A^2 - B^2))
    // where |B| < A.
    constexpr int kSteps = 64;
    double sum = 0;
    const double sq = std::sin(q);
    for (int k = 0; k < kSteps; ++k) {
      const double t = r * (k + 0.5) / kSteps, A = sq * std::sin(t), B = cq * std::cos(t);
      double ring = 0;
      if (B >= A)
        ring = 2 * std::numbers::pi * B;
      else if (B > -A)
        ring = 2 * (B * std::acos(-B / A) + std::sqrt(A * A - B * B));
      sum += ring * std::sin(t);
    }
    return L * sum * (r / kSteps);
  }
};

}  // namespace qmcrad::solver::detail
