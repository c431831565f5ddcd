#pragma once
// The gather pass (docs/ALGORITHM.md sections 2 and 5): pixels from a saved solution.
//
// Per pixel, OS eye rays through Halton (2, 3) positions in the pixel (eq. 10). At the first
// diffuse hit x (after up to mirror_depth mirror reflections, each scaled by the mirror's
// reflectance):
//  - emission L0(x) when the eye sees an emitting side;
//  - direct light T L0 (eq. 6), by solid-angle sampling of the light triangles (Arvo's
//    spherical-triangle sampling; area sampling with the geometry term for tiny solid
//    angles) and a shadow ray. With LS lights, OS samples and a random permutation pi_p of
//    the lights that changes from pixel to pixel: when LS <= OS, sample j evaluates light
//    pi_p(j mod LS), weighted by LS; when LS <= 4 OS, sample j evaluates pi_p(j),
//    pi_p(j + OS), ..., weighted by OS, so that over a pixel every light is used once.
//    With more lights, each sample picks one light in proportion to its power. Each
//    sample's estimate is unbiased (pi_p is uniform), but a light is evaluated at one
//    point of the pixel: where its contribution changes fast across a pixel (near edges)
//    single pixels scatter (10-18% in the furnace cube's worst 1%, 0.7% median), while
//    all_lights evaluates every light at every sample;
//  - indirect light T T L (eq. 9): SR cosine-distributed gather rays (Owen-scrambled
//    Sobol pairs per eye sample), each adding the reflected radiance L_A of the triangle
//    side (or element, found from the hit's barycentric coordinates) it hits (never L0: that is in the direct part), times rho(x). With neighbour
//    reuse, the gather rays of the 8 neighbouring pixels whose first hit lies on the same
//    triangle (and side) are averaged in: a low-pass filter on indirect light only.
// Rays that escape see the background. Deterministic for any thread count: every pixel
// depends on (seed, pixel) only.

#include <atomic>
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
  std::uint32_t light_samples = 1;       ///< N of eq. 6: stratified samples per light evaluated
  /// Every light at every eye sample (LS x N shadow rays each) instead of the per-pixel
  /// permutation: exact per point rather than on average over the pixel's samples.
  bool all_lights = false;
  bool neighbours = true;
  bool direct = true, indirect = true;   ///< for tests and studies
  bool emission = true;                  ///< the emitted L0 the eye sees (off: reflected light only)
  std::uint32_t mirror_depth = 8;
  /// An element solution's L_A read linearly across each element from the per-vertex
  /// reconstruction (solution.hpp, smooth_radiance) instead of constant per element.
  bool smooth = false;
  unsigned threads = 1;
  std::uint64_t seed = 0;
  scene::Color background{};
  /// When set, the rows traced so far are counted here (a tool may poll it for progress).
  std::atomic<std::uint32_t>* rows_done = nullptr;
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
