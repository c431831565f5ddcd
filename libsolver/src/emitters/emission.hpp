#pragma once
// What an emitter gives either pass (internal; Emitters in emitters.hpp hands them out).

#include <cstdint>

#include "qmcrad/scene/scene.hpp"
#include "qmcrad/solver/emitters.hpp"

#include "../sampling.hpp"

namespace qmcrad::solver::detail {

// What a pass keeps of an emitter to reach it without another look-up: its kind, the
// kind's own index (a Triangle's: its scene triangle; a light source's: its index in
// Scene::light_sources) and whether it emits on both sides.
struct EmitterRef {
  std::uint32_t index = 0;
  EmitterKind kind = EmitterKind::Triangle;
  bool two_sided = false;
};

// A particle's start (the particle pass): where it leaves from, the normal of the side it
// leaves (the axis of a cosine-distributed direction; the side its ray is spawned on),
// the scene triangle it lies on (kNoTriangle: none; a start on one is moved off its edges
// before the cast) and its direction: cosine-distributed about n from the walk's two
// direction coordinates (cosine), or d.
struct Emission {
  scene::Vec3 p, n;
  std::uint32_t triangle = kNoTriangle;
  bool cosine = true;
  scene::Vec3 d{};
  // weighted: the start's power is the power table's times weight per channel (an emission
  // texture's L0(x) over the emitter's bound, in [0, 1]).
  bool weighted = false;
  scene::Color weight{1, 1, 1};
};

// One sample of the light an emitter sends to a shading point x (the gather pass):
// direction is the unit vector from x towards it, and the shadow ray runs from x to target
// (just off the emitter's surface, on x's side). The reflected radiance's estimate is
// rho / pi * cos(theta_x) * inv_pdf * radiance; a delta emitter (a point or a direction:
// no area: its type says so) gives as radiance the irradiance it brings per unit of
// cosine, and inv_pdf 1.
// valid false: the sample brings nothing, and no shadow ray is cast.
struct Incident {
  bool valid = false;
  scene::Vec3 direction{}, target{};
  scene::Color radiance{};
  double inv_pdf = 0;  // 1 / the density of direction in solid angle
};

// An emitter as seen from a point: what its samples there share, set up once (view()).
struct EmitterView {
  std::uint32_t emitter = 0;
  scene::Vec3 n{};          // the point's (shading) normal
  bool lit = false;         // the point is on a side the emitter lights (else it brings nothing)
  SphericalTriangle sph{};  // Triangle: the solid angle it subtends
};

}  // namespace qmcrad::solver::detail
