#pragma once
// The Point, Spot and Directional emitter kinds (internal; emitters.hpp dispatches to
// them). Points and spots (PointLights, below): a light source of the scene (scene::Light)
// at a position, with intensity I(w) = I0 f(w), f = 1
// for a point and the spot's falloff (scene::spot_falloff) about its axis. Power
// I0 times the falloff's integral over the sphere (scene::intensity_solid_angle).
//  - A particle starts at the position in a direction drawn exactly in proportion to
//    I(w): uniform on the sphere (point), or cos t drawn from the falloff's density by
//    inverting its cumulative (a spot), so that every particle of the light carries the
//    same power and the tallies stay exact.
//  - At x it is a delta light: one direction, towards the position, bringing
//    I(w) / d^2 per unit of cos(theta_x), without noise; a shadow ray to the position.

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "qmcrad/scene/scene.hpp"
#include "qmcrad/solver/emitters.hpp"

#include "../sampling.hpp"
#include "emission.hpp"

namespace qmcrad::solver::detail {

// The cube root of v >= 0 by Newton's method from a power-of-two guess: the same bits on
// every machine (libm's cbrt is not required to round correctly), to within 2 ulp.
inline double portable_cbrt(double v) {
  if (!(v > 0)) return 0;
  int e = 0;
  (void)std::frexp(v, &e);  // v = m 2^e, m in [0.5, 1): exact
  // 2^floor(e / 3): within a factor 4 of the root. Newton's step overshoots a guess below
  // the root and then descends to it, doubling its digits a step.
  double x = std::ldexp(1.0, (e >= 0 ? e : e - 2) / 3);
  for (int i = 0; i < 60; ++i) {
    const double next = x - (x * x * x - v) / (3 * x * x);
    if (next == x) break;
    x = next;
  }
  return x;
}

// What a delta light at p brings to x when it sends intensity I (W/sr) towards x: I / d^2
// per unit of cos(theta_x), from p's direction, the shadow ray ending at p.
inline Incident from_position(scene::Vec3 p, const scene::Color& I, scene::Vec3 x) {
  const scene::Vec3 d = p - x;
  const double r2 = scene::dot(d, d);
  if (!(r2 > 0)) return {};
  Incident in;
  in.valid = true;
  in.direction = (1 / std::sqrt(r2)) * d;
  in.target = p;
  in.radiance = (1 / r2) * I;
  in.inv_pdf = 1;
  return in;
}

struct PointLights {
  static constexpr EmitterType kType = EmitterType::DeltaPosition;

  static scene::Color power(const scene::Light& l) { return scene::intensity_solid_angle(l) * l.intensity; }

  // The cosine from the axis of a spot's direction for u uniform in [0, 1): the falloff's
  // mass is (ci - co) / 3 on the ramp [co, ci] (density ((mu - co) / (ci - co))^2) and
  // 1 - ci on the full cone [ci, 1]; u runs over the ramp first.
  static double spot_cosine(const scene::Light& l, double u) {
    const double ci = std::cos(l.inner_cone), co = std::cos(l.outer_cone);
    const double ramp = (ci - co) / 3, full = 1 - ci;
    const double t = u * (ramp + full);
    if (t < ramp) return co + (ci - co) * portable_cbrt(t / ramp);  // (mu - co)^3 / (3 (ci - co)^2) = t
    return std::min(ci + (t - ramp), 1.0);
  }

  // A particle's start, its direction from (u2, u3).
  static Emission emit(const scene::Light& l, double u2, double u3) {
    Emission e;
    e.p = l.position;
    e.triangle = kNoTriangle;
    e.cosine = false;
    const bool spot = l.kind == scene::Light::Kind::Spot;
    const double mu = spot ? spot_cosine(l, u2) : 1 - 2 * u2;  // uniform on the sphere: mu uniform in (-1, 1]
    const double sin_t = std::sqrt(std::max(0.0, 1 - mu * mu));
    double sp = 0, cp = 0;
    sincos_2pi(u3, sp, cp);
    const scene::Vec3 axis = spot ? l.direction : scene::Vec3{0, 0, 1};
    scene::Vec3 t, b;
    frame(axis, t, b);
    e.d = normalized(mu * axis + (sin_t * cp) * t + (sin_t * sp) * b);
    e.n = e.d;  // no surface: the ray starts epsilon along its own direction
    return e;
  }

  // The falloff towards x (1 for a point).
  static double falloff(const scene::Light& l, scene::Vec3 x) {
    if (l.kind == scene::Light::Kind::Point) return 1;
    const scene::Vec3 d = x - l.position;
    const double len = scene::length(d);
    if (!(len > 0)) return 0;
    return scene::spot_falloff(l, scene::dot(d, l.direction) / len);
  }

  static bool illuminates(const scene::Light& l, scene::Vec3 x) { return falloff(l, x) > 0; }

  static Incident incident(const scene::Light& l, scene::Vec3 x) {
    return from_position(l.position, falloff(l, x) * l.intensity, x);
  }

  static double unoccluded(const scene::Light& l, scene::Vec3 x, scene::Vec3 n) {
    const Incident in = incident(l, x);
    return in.valid ? in.radiance.sum() * std::max(0.0, scene::dot(n, in.direction)) : 0.0;
  }
};

// The Directional kind: parallel light of irradiance E (on a plane facing it) travelling
// along the unit direction d, from outside the scene's bounding sphere (centre c, radius
// R: half its bounding box's diagonal). Power E pi R^2: the light crossing the sphere's
// disc at right angles to d.
//  - A particle starts uniformly on that disc, moved 2 R back against d (outside the
//    sphere), travelling along d.
//  - At x it is a delta light from -d, bringing E per unit of cos(theta_x); the shadow
//    ray runs out of the sphere.
struct DirectionalLights {
  static constexpr EmitterType kType = EmitterType::DeltaDirection;

  static double radius(const scene::Scene& s) { return 0.5 * s.bounds().diagonal(); }

  static scene::Color power(const scene::Scene& s, const scene::Light& l) {
    const double R = radius(s);
    return (std::numbers::pi * R * R) * l.irradiance;
  }

  // A start on the disc from (u0, u1): radius R sqrt(u0), angle 2 pi u1.
  static Emission emit(const scene::Scene& s, const scene::Light& l, double u0, double u1) {
    const double R = radius(s), r = R * std::sqrt(u0);
    double sp = 0, cp = 0;
    sincos_2pi(u1, sp, cp);
    scene::Vec3 t, b;
    frame(l.direction, t, b);
    Emission e;
    e.p = s.bounds().centre() - (2 * R) * l.direction + (r * cp) * t + (r * sp) * b;
    e.n = l.direction;
    e.d = l.direction;
    e.triangle = kNoTriangle;
    e.cosine = false;
    return e;
  }

  // Where a shadow ray from x along the unit w is past the sphere: |x + t w - c| >=
  // t - |x - c| > R for t = 2 R + |x - c|.
  static scene::Vec3 beyond(const scene::Scene& s, scene::Vec3 x, scene::Vec3 w) {
    return x + (2 * radius(s) + scene::length(x - s.bounds().centre())) * w;
  }

  static Incident incident(const scene::Scene& s, const scene::Light& l, scene::Vec3 x) {
    Incident in;
    in.valid = true;
    in.direction = -1.0 * l.direction;
    in.target = beyond(s, x, in.direction);
    in.radiance = l.irradiance;
    in.inv_pdf = 1;
    return in;
  }

  static double unoccluded(const scene::Light& l, scene::Vec3 n) {
    return l.irradiance.sum() * std::max(0.0, -scene::dot(n, l.direction));
  }
};

}  // namespace qmcrad::solver::detail
