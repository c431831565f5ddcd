#pragma once
// Emitters: what a scene's light comes from. An emitter is of a kind: a triangle whose
// material emits, or one of the scene's light sources (scene::Light: a point, a spot, a
// parallel light, a photometric luminaire, a sky). Both passes reach emitters through one
// interface (libsolver/src/emitters/): the particle pass chooses among them by power and
// starts a particle on the one chosen; the gather pass samples the light one sends to a
// point, and asks them what a ray that leaves the scene sees. Each kind declares its type
// (EmitterType), which is all a pass asks of it beyond those calls.

#include <cstdint>
#include <string>
#include <vector>

#include "qmcrad/scene/scene.hpp"

namespace qmcrad::solver {

enum class EmitterKind : std::uint8_t {
  Triangle,     ///< a triangle whose material emits: Lambertian radiance L0 on its lit side(s)
  Point,        ///< a point light: isotropic intensity (a delta in position)
  Spot,         ///< a spot light: intensity on its axis with a falloff between two cones
  Directional,  ///< parallel light from outside the scene (a delta in direction)
  Goniometric,  ///< a point light with a photometric file's intensity table
  Sky,          ///< light from every direction above the horizon
  Ground,       ///< a sky's ground: light from every direction below the horizon
  Sun,          ///< a disc of uniform radiance from outside the scene
};

/// How an emitter's light reaches a point, as pbrt-v4's lights declare it (LightType):
/// what the passes ask of a kind instead of telling kinds apart.
enum class EmitterType : std::uint8_t {
  DeltaPosition,   ///< from one point (point, spot, goniometric): one direction at a point, no area to sample
  DeltaDirection,  ///< from one direction (a parallel light), from outside the scene
  Area,            ///< from a surface of the scene (an emitting triangle): sampled over its solid angle
  Infinite,        ///< from directions outside the scene (a sky): sampled over them; escaping rays see it
};

/// Whether the type sends light to a point from one direction only (no noise in the gather
/// pass: one shadow ray is exact).
inline constexpr bool is_delta(EmitterType type) {
  return type == EmitterType::DeltaPosition || type == EmitterType::DeltaDirection;
}

/// A scene's light as the tools list it: each light source by itself, the emitting
/// triangles as one entry (kind "surfaces", count their number).
struct LightSummary {
  std::string kind;  ///< "surfaces", "point", "spot", "directional", "goniometric", "sky", "ground", "sun"
  std::string name;  ///< the light source's; "emissive triangles" for the surfaces
  std::size_t count = 1;
  /// The power the particle pass emits in expectation, W per channel (both sides of
  /// two-sided emitters; a directional light's or a sky's through the scene's bounding disc).
  scene::Color flux;
  /// A sun's position at the scene's site (degrees; azimuth clockwise from north), where
  /// the scene has a site.
  bool placed = false;
  double altitude_deg = 0, azimuth_deg = 0;
  /// A sky's illuminance on an unobstructed horizontal plane, a directional light's or a
  /// sun's on a plane facing it (lx; 0 for the others).
  double illuminance_lux = 0;
};
std::vector<LightSummary> light_summary(const scene::Scene& scene);

/// A triangle index that is none: where a particle starts off every surface.
inline constexpr std::uint32_t kNoTriangle = 0xFFFFFFFFu;

}  // namespace qmcrad::solver
