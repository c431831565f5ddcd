#pragma once
// The gather pass (ALGORITHM.md sections 2 and 5): pixels from a saved solution.
//
// Per pixel, OS eye rays through Halton (2, 3) positions in the pixel (eq. 10). At the first
// diffuse hit x (after up to mirror_depth mirror reflections, each scaled by the mirror's
// reflectance):
//  - emission L0(x) when the eye sees an emitting side;
//  - direct light T L0 (eq. 6), by area sampling of the light triangles with the geometry
//    term and a shadow ray. With LS lights and OS samples, when LS <= 4 OS each sample of
//    a pixel evaluates the lights pi_p(j), pi_p(j + OS), ... of a random permutation pi_p
//    that changes from pixel to pixel, weighted by OS: over a pixel every light is used
//    once. With more lights, each sample picks one light in proportion to its power;
//  - indirect light T T L (eq. 9): SR cosine-distributed gather rays (Owen-scrambled
//    Sobol pairs per eye sample), each adding the reflected radiance L_A of the triangle
//    side it hits (never L0: that is in the direct part), times rho(x). With neighbour
//    reuse, the gather rays of the 8 neighbouring pixels whose first hit lies on the same
//    triangle (and side) are averaged in: a low-pass filter on indirect light only.
// Rays that escape see the background. Deterministic for any thread count: every pixel
// depends on (seed, pixel) only.

#include <cstdint>
#include <vector>

#include "qmcrad/scene/ray_caster.hpp"
#include "qmcrad/scene/scene.hpp"
#include "qmcrad/solver/solution.hpp"

namespace qmcrad::solver {

struct RenderOptions {
  std::uint32_t width = 0, height = 0;  ///< 0: the camera's
  std::uint32_t spp = 4;                 ///< OS: eye rays per pixel
  std::uint32_t gather = 16;             ///< SR: gather rays per eye ray
  bool neighbours = true;
  bool direct = true, indirect = true;   ///< for tests and studies
  std::uint32_t mirror_depth = 8;
  unsigned threads = 1;
  std::uint64_t seed = 0;
  scene::Color background{};
};

struct RenderStats {
  std::uint64_t pixels = 0, eye_rays = 0, shadow_rays = 0, gather_rays = 0;
  double seconds = 0;
};

struct RenderedImage {
  std::uint32_t width = 0, height = 0;
  std::vector<float> rgb;  ///< linear radiance, 3 floats per pixel, row 0 at the top
  RenderStats stats;
};

/// Throws std::invalid_argument for a solution of another size, zero OS or a bad size.
RenderedImage render(const scene::Scene& scene, const scene::RayCaster& caster, const Solution& solution,
                     const scene::Camera& camera, const RenderOptions& options);

}  // namespace qmcrad::solver
