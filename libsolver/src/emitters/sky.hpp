#pragma once
// The Sky emitter kind (internal; emitters.hpp dispatches to it): light from every
// direction above the horizon (the light's direction is the zenith), of luminance
// scene::sky_radiance (uniform, or the CIE overcast sky), given by E_h, the irradiance of
// an unobstructed horizontal plane. From outside the scene's bounding sphere (centre c,
// radius R) it sends through the sphere's disc at right angles to each direction w
// pi R^2 L(w) dw: power pi R^2 times the integral of L over the sky, 2 E_h (uniform) or
// 12 E_h / 7 (overcast: Lz (1 + 2 s) / 3 integrated over s = sin(elevation) in [0, 1]
// times 2 pi, with Lz = 9 E_h / (7 pi)).
//  - A particle's direction towards the sky, w, is drawn in proportion to L(w): s uniform
//    (uniform sky) or of density (1 + 2 s) / 2 (overcast: s = (sqrt(1 + 8 u) - 1) / 2), the
//    azimuth uniform; it starts on the disc (uniform, from the birth's first two
//    coordinates) moved 2 R towards the sky, travelling along -w.
//  - At x (normal n) a sample is a cosine-distributed direction about n (inv_pdf pi / cos):
//    the estimate rho L(w), zero below the horizon; the shadow ray runs out of the sphere.
//  - A ray that leaves the scene along w sees L(w) (radiance(): Emitters::escaped).
//  - Its unoccluded contribution at x is exact: with cos a = n . zenith, E_h (1 + cos a) / 2
//    for the uniform sky; for the overcast one the uniform part Lz / 3 plus the sine part,
//    (2 Lz / 3) (2 / 3) ((pi - a) cos a + sin a) (the integral of (w . zenith)(w . n) over
//    the directions above both planes).

#include <algorithm>
#include <cmath>
#include <numbers>

#include "qmcrad/scene/scene.hpp"
#include "qmcrad/solver/emitters.hpp"

#include "../sampling.hpp"
#include "emission.hpp"
#include "punctual.hpp"

namespace qmcrad::solver::detail {

struct SkyLights {
  static constexpr EmitterType kType = EmitterType::Infinite;

  // The integral of the sky's luminance over its directions per unit of E_h.
  static double luminance_integral(const scene::Light& l) {
    return l.sky_model == scene::Light::SkyModel::Uniform ? 2.0 : 12.0 / 7;
  }

  static scene::Color power(const scene::Scene& s, const scene::Light& l) {
    const double R = DirectionalLights::radius(s);
    return (std::numbers::pi * R * R * luminance_integral(l)) * l.irradiance;
  }

  static Emission emit(const scene::Scene& s, const scene::Light& l, double u0, double u1, double u2, double u3) {
    const double sin_e = l.sky_model == scene::Light::SkyModel::Uniform ? u2 : 0.5 * (std::sqrt(1 + 8 * u2) - 1);
    const double cos_e = std::sqrt(std::max(0.0, 1 - sin_e * sin_e));
    double sp = 0, cp = 0;
    sincos_2pi(u3, sp, cp);
    scene::Vec3 t, b;
    frame(l.direction, t, b);
    const scene::Vec3 w = normalized(sin_e * l.direction + (cos_e * cp) * t + (cos_e * sp) * b);
    scene::Light beam;  // the parallel light of direction -w, born on its disc
    beam.direction = -1.0 * w;
    return DirectionalLights::emit(s, beam, u0, u1);
  }

  static Incident incident(const scene::Scene& s, const scene::Light& l, scene::Vec3 x, scene::Vec3 n, double u1, double u2) {
    const scene::Vec3 w = cosine_direction(n, u1, u2);
    const double c = scene::dot(w, n);
    const scene::Color L = scene::sky_radiance(l, w);
    if (!(c > 0) || !(L.sum() > 0)) return {};
    Incident in;
    in.valid = true;
    in.direction = w;
    in.target = x + (2 * DirectionalLights::radius(s) + scene::length(x - s.bounds().centre())) * w;
    in.radiance = L;
    in.inv_pdf = std::numbers::pi / c;
    return in;
  }

  // What a ray that leaves the scene along w (unit) sees of the sky: L(w).
  static scene::Color radiance(const scene::Light& l, scene::Vec3 w) { return scene::sky_radiance(l, w); }

  static double unoccluded(const scene::Light& l, scene::Vec3 n) {
    const double ca = std::clamp(scene::dot(n, l.direction), -1.0, 1.0);
    const double uniform = (1 + ca) / 2;  // E / E_h of a uniform sky
    if (l.sky_model == scene::Light::SkyModel::Uniform) return l.irradiance.sum() * uniform;
    const double a = std::acos(ca), Lz = 9 / (7 * std::numbers::pi);  // per unit of E_h
    const double sine_part = (2 * Lz / 3) * (2.0 / 3) * ((std::numbers::pi - a) * ca + std::sin(a));
    return l.irradiance.sum() * ((Lz / 3) * std::numbers::pi * uniform + sine_part);
  }
};

}  // namespace qmcrad::solver::detail
