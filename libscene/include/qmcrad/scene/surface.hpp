#pragma once
// What a surface does to light arriving at it: respond(), the one function every ray and
// walk asks (the particle pass's walks, the gather pass's eye, gather and shadow rays). Its
// answer is the response's lobes, what leaves the surface and how, each with its weight
// per channel; the rest of the light is absorbed:
//  - diffuse: reflected as by a Lambertian surface, of reflectance rho (a texture's at the
//    point); such a surface holds a radiosity (the particle pass's tallies);
//  - specular: reflected as by a mirror, about the face normal;
//  - transmission: passing straight on (a thin pane), the direction unchanged.
// Glass's two lobes and their weights depend on the angle of arrival (pane()): a caller
// gives respond() the cosine between the arriving ray and the face.
// Which lobes a material has is its kind's (lobes()); a new kind is a MaterialKind, its
// catalogue entry (scene.hpp, kMaterialKinds) and its case here. The unlit back of a
// one-sided face absorbs everything: it has no lobe.

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "qmcrad/scene/scene.hpp"

namespace qmcrad::scene {

/// A set of lobes (Lobes::has).
struct Lobes {
  static constexpr std::uint8_t kDiffuse = 1, kSpecular = 2, kTransmission = 4;
  std::uint8_t bits = 0;
  constexpr bool has(std::uint8_t lobe) const { return (bits & lobe) != 0; }
  constexpr bool none() const { return bits == 0; }
};

/// The lobes a material of this kind responds with (their weights may be zero: a black
/// diffuse surface still holds a radiosity, of which it reflects nothing).
constexpr Lobes lobes(MaterialKind kind) {
  switch (kind) {
    case MaterialKind::Diffuse: return {Lobes::kDiffuse};
    case MaterialKind::Mirror: return {Lobes::kSpecular};
    case MaterialKind::Glass: return {Lobes::kSpecular | Lobes::kTransmission};
  }
  return {};
}

/// A thin pane's reflectance and transmittance (the rest it absorbs) for light arriving at
/// cosine mu to its normal, per channel: Radiance's glass model. Each face reflects by
/// Fresnel's equations (index n, the s and p polarisations averaged), light crossing the
/// pane keeps d = t^(1 / cos(refracted)) of itself (t: one normal crossing's share), and
/// the interreflections between the faces are summed:
///   T = 1/2 sum_{r in s, p} (1 - r)^2 d / (1 - r^2 d^2),
///   R = 1/2 sum_{r in s, p} r (1 + (1 - 2r) d^2) / (1 - r^2 d^2).
/// t comes from the normal transmittance Tn by solving Tn = (1 - r0)^2 t / (1 - r0^2 t^2),
/// r0 = ((n - 1) / (n + 1))^2 (for n = 1.52 this is Radiance's transmissivity formula).
/// With no absorption (d = 1) R + T = 1 exactly; R and T both grow with d, so the channel
/// of the largest T has the largest R (a walk's choice between them relies on it).
struct PaneWeights {
  Color reflected, transmitted;
};
/// What a lossless pane of index n transmits at normal incidence: (1 - r0) / (1 + r0)
/// (0.9183 for n = 1.52); a glass's transmittance is at most this.
inline double pane_limit(double n) {
  const double r0 = (n - 1) * (n - 1) / ((n + 1) * (n + 1));
  return (1 - r0) / (1 + r0);
}
/// One normal crossing's share t for the normal transmittance tn of a pane of index n.
inline double pane_crossing(double tn, double n) {
  const double r0 = (n - 1) * (n - 1) / ((n + 1) * (n + 1));
  if (!(tn > 0)) return 0;
  if (!(r0 > 0)) return tn;
  const double a = (1 - r0) * (1 - r0);
  // The positive root of r0^2 tn t^2 + a t - tn = 0, written without cancellation.
  return std::min(1.0, 2 * tn / (a + std::sqrt(a * a + 4 * r0 * r0 * tn * tn)));
}
inline PaneWeights pane(const Material& m, double mu) {
  mu = std::clamp(std::abs(mu), 1e-9, 1.0);
  const double n = m.ior;
  const double c2 = std::sqrt(std::max(0.0, 1 - (1 - mu * mu) / (n * n)));  // the refracted ray's cosine
  const double rs = (mu - n * c2) / (mu + n * c2), rp = (c2 - n * mu) / (c2 + n * mu);
  const double r[2] = {rs * rs, rp * rp};
  auto channel = [&](double tn, double& refl, double& trans) {
    const double d = std::pow(pane_crossing(tn, n), 1 / c2), d2 = d * d;
    refl = trans = 0;
    for (const double ri : r) {
      const double den = 1 - ri * ri * d2;
      trans += 0.5 * (1 - ri) * (1 - ri) * d / den;
      refl += 0.5 * ri * (1 + (1 - 2 * ri) * d2) / den;
    }
  };
  PaneWeights w;
  channel(m.transmittance.r, w.reflected.r, w.transmitted.r);
  channel(m.transmittance.g, w.reflected.g, w.transmitted.g);
  channel(m.transmittance.b, w.reflected.b, w.transmitted.b);
  return w;
}

/// Whether every kind responds with one lobe at most: then a ray or a walk follows the
/// lobe a surface has, without a choice among several (a kind with two, such as glass's
/// reflection and transmission, needs one: a caller that relies on this asserts it).
constexpr bool one_lobe_each() {
  for (const MaterialKindInfo& k : kMaterialKinds) {
    const std::uint8_t b = lobes(k.kind).bits;
    if (b & (b - 1)) return false;
  }
  return true;
}

/// Whether some kind transmits light: without one, a shadow ray is stopped by the first
/// surface it meets (the ray caster's occlusion test); with one, it asks the response of
/// every surface on its way (a caller that relies on its absence asserts it).
constexpr bool some_kind_transmits() {
  for (const MaterialKindInfo& k : kMaterialKinds)
    if (lobes(k.kind).has(Lobes::kTransmission)) return true;
  return false;
}

/// A surface's answer to light arriving at it (respond()).
struct Response {
  Lobes lobes;
  /// false: the light arrived on the back of a one-sided face, which absorbs it all.
  bool lit = true;
  Color diffuse{};      ///< the diffuse lobe's weight: the reflectance rho at the point
  Color specular{};     ///< the specular lobe's: the mirror's reflectance
  Color transmitted{};  ///< the transmission lobe's
};

/// The response of triangle t's side (its back, or its front) at the point of barycentric
/// weights b1, b2 of its vertices 1 and 2 to the light arriving there along the direction
/// arriving (of any length; zero: along the normal). Only glass's weights depend on it, so
/// only a pane takes its cosine (a ray's hot loop pays nothing for it elsewhere). A pane's
/// triangles are always two-sided (the Scene makes them so): light crosses them both ways.
inline Response respond(const Scene& s, std::size_t t, bool back, double b1, double b2, Vec3 arriving = {}) {
  if (back && !s.is_two_sided(t)) return {{}, false, {}, {}, {}};
  const Material& m = s.material_of(t);
  switch (m.kind) {
    case MaterialKind::Diffuse:
      return {lobes(m.kind), true, m.reflectance_map ? s.reflectance_at(t, b1, b2) : m.reflectance, {}, {}};
    case MaterialKind::Mirror: return {lobes(m.kind), true, {}, m.reflectance, {}};
    case MaterialKind::Glass: {
      const double len = length(arriving);
      const PaneWeights w = pane(m, len > 0 ? dot(arriving, s.normal()[t]) / len : 1.0);
      return {lobes(m.kind), true, {}, w.reflected, w.transmitted};
    }
  }
  return {{}, true, {}, {}, {}};
}

}  // namespace qmcrad::scene
