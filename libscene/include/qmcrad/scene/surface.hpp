#pragma once
// What a surface does to light arriving at it: respond(), the one function every ray and
// walk asks (the particle pass's walks, the gather pass's eye, gather and shadow rays). Its
// answer is the response's lobes, what leaves the surface and how, each with its weight
// per channel; the rest of the light is absorbed:
//  - diffuse: reflected as by a Lambertian surface, of reflectance rho (a texture's at the
//    point); such a surface holds a radiosity (the particle pass's tallies);
//  - specular: reflected as by a mirror, about the face normal;
//  - transmission: passing straight on (a thin pane), the direction unchanged.
// Which lobes a material has is its kind's (lobes()); a new kind is a MaterialKind, its
// catalogue entry (scene.hpp, kMaterialKinds) and its case here. The unlit back of a
// one-sided face absorbs everything: it has no lobe.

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
  }
  return {};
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
/// weights b1, b2 of its vertices 1 and 2 to the light arriving there.
inline Response respond(const Scene& s, std::size_t t, bool back, double b1, double b2) {
  if (back && !s.is_two_sided(t)) return {{}, false, {}, {}, {}};
  const Material& m = s.material_of(t);
  switch (m.kind) {
    case MaterialKind::Diffuse:
      return {lobes(m.kind), true, m.reflectance_map ? s.reflectance_at(t, b1, b2) : m.reflectance, {}, {}};
    case MaterialKind::Mirror: return {lobes(m.kind), true, {}, m.reflectance, {}};
  }
  return {{}, true, {}, {}, {}};
}

}  // namespace qmcrad::scene
