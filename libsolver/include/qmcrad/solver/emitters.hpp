#pragma once
// Emitters: what a scene's light comes from. An emitter is of a kind (today Triangle, a
// triangle whose material emits; a point, spot, directional or goniometric light is a kind
// of its own). Both passes reach emitters through one interface (libsolver/src/emitters/):
// the particle pass chooses among them by power (PowerTable, particle.hpp) and starts a
// particle on the one chosen; the gather pass samples the light one sends to a point.

#include <cstdint>

namespace qmcrad::solver {

enum class EmitterKind : std::uint8_t {
  Triangle,  ///< a triangle whose material emits: Lambertian radiance L0 on its lit side(s)
};

/// What a pass keeps of an emitter to reach it without another look-up: its kind, the
/// kind's own index (a Triangle's: its scene triangle) and whether it emits on both sides.
struct EmitterRef {
  std::uint32_t index = 0;
  EmitterKind kind = EmitterKind::Triangle;
  bool two_sided = false;
};

/// A triangle index that is none: where a particle starts off every surface.
inline constexpr std::uint32_t kNoTriangle = 0xFFFFFFFFu;

}  // namespace qmcrad::solver
