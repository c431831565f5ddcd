#pragma once
// The gather pass (docs/ALGORITHM.md sections 2 and 5): pixels from a saved solution.
//
// Per pixel, OS eye rays through positions in the pixel of an extensible sequence
// (pixel_samples: an Owen-scrambled Sobol (0,2)-sequence per pixel by default, or the
// paper's Halton (2, 3) points of eq. 10); with adaptive oversampling (max_spp > spp) a pixel whose samples disagree gets more of
// the same extensible sequence, in rounds that double its count, until its standard error is below pixel_error (relative to the
// larger of its own luminance and the image's mean) or it has max_spp. At the first diffuse hit x (after up to mirror_depth
// mirror reflections, each scaled by the mirror's reflectance):
//  - emission L0(x) when the eye sees an emitting side;
//  - direct light T L0 (eq. 6), by solid-angle sampling of the light triangles (Arvo's
//    spherical-triangle sampling; area sampling with the geometry term for tiny solid
//    angles) and a shadow ray; the light sources (point, spot, directional, photometric:
//    delta lights) by one shadow ray each, without noise, every one at every eye sample
//    up to 16 of them (beyond, they join the choice below). Which lights a sample
//    evaluates is the light choice:
//      auto (the default): all up to 16 lights, local up to 64, stratified above (the
//        lowest error x time measured, docs/RESULTS.md);
//      all: every light at every sample (LS x N shadow rays), each light's points from
//        its own Owen-scrambled Sobol (0,2)-sequence over the pixel's samples;
//      local: one light per light sample, chosen in proportion to its unoccluded
//        contribution at x (exact, Lambert's formula; mixed with its power, so that every
//        light x may see can be chosen), the light and the point on it drawn jointly from
//        one Owen-scrambled Sobol (0,2)-sequence over the pixel's samples: over a pixel
//        the samples are stratified across the union of the lights (O(LS) per sample;
//        above 64 lights it is stratified);
//      stratified: the same, the lights in proportion to their power only;
//      permutation: the paper's per-pixel random permutation pi_p of the lights: when
//        LS <= OS, sample j evaluates light pi_p(j mod LS), weighted by LS; when
//        LS <= 4 OS, sample j evaluates pi_p(j mod OS), pi_p(j mod OS + OS), ...,
//        weighted by OS; with more lights one light in proportion to its power. A light
//        is evaluated at one point of the pixel, so that pixels where its contribution
//        changes fast scatter (10-18% in the furnace cube's worst 1%);
//  - indirect light T T L (eq. 9): SR cosine-distributed gather rays (Owen-scrambled
//    Sobol pairs per eye sample), each adding the reflected radiance L_A of the triangle
//    side (or element, found from the hit's barycentric coordinates) it hits (never L0: that is in the direct part), times
//    rho(x). With neighbour reuse, the gather rays of the 8 neighbouring pixels whose first hit lies on the same triangle (and
//    side) are averaged in: a low-pass filter on indirect light only.
// Rays that escape see the background. Deterministic for any thread count: every pixel
// depends on (seed, pixel) only (and, with a time budget, on the number of rounds done).

#include <atomic>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "qmcrad/scene/ray_caster.hpp"
#include "qmcrad/scene/scene.hpp"
#include "qmcrad/solver/solution.hpp"

namespace qmcrad::solver {

/// Which lights an eye sample's direct light evaluates (see the header comment).
enum class LightChoice { Auto, Local, Stratified, All, Permutation };

/// Auto evaluates every light at every sample up to this many lights, then Local.
inline constexpr std::uint32_t kMaxAllLights = 16;
/// Above this many lights, Local is Stratified: its table costs O(lights) per light sample.
inline constexpr std::uint32_t kMaxLocalLights = 64;

/// A light choice as the tools name and describe it (the catalogue: one entry a choice).
struct LightChoiceInfo {
  LightChoice kind;
  std::string_view name;         ///< "auto", "all", "local", "stratified", "permutation"
  std::string_view description;  ///< one line for a tool's help
};
std::span<const LightChoiceInfo> light_choice_catalogue();
/// A name of the catalogue; throws std::invalid_argument naming the word and the known ones otherwise.
LightChoice parse_light_choice(std::string_view name);
std::string_view light_choice_name(LightChoice c);

/// Where a pixel's eye samples lie in its square.
///  - OwenSobol: the first two Sobol dimensions, Owen-scrambled per pixel (a key hashed from
///    the seed and the pixel): in every pixel a (0,2)-sequence (each power-of-two prefix one
///    sample per elementary interval; a pixel given more samples keeps its first ones), each
///    sample uniform over the pixel, and neighbouring pixels' patterns independent, so
///    that an edge's error is noise that averages out along it, not a band.
///  - Halton: the paper's (eq. 10) Halton (2, 3) points, the same in every pixel: an edge
///    crossing a row at the same height in each pixel gets the same coverage error in all.
enum class PixelSamples { OwenSobol, Halton };

/// A pixel sampler as the tools name and describe it.
struct PixelSamplesInfo {
  PixelSamples kind;
  std::string_view name;         ///< "owen-sobol", "halton"
  std::string_view description;  ///< one line for a tool's help
};
std::span<const PixelSamplesInfo> pixel_samples_catalogue();
/// A name of the catalogue; throws std::invalid_argument naming the word and the known ones otherwise.
PixelSamples parse_pixel_samples(std::string_view name);
std::string_view pixel_samples_name(PixelSamples p);

/// A render's progress, for a tool to poll: the pass (0 the first, then the adaptive
/// rounds), the rows of it traced, and the pixels the round extends.
struct RenderProgress {
  std::atomic<std::uint32_t> round{0}, rows{0}, pixels{0};
};

inline constexpr std::uint32_t kPortalSamplesAtPoints = 128, kPortalSamplesInImages = 16;
inline constexpr std::uint32_t kSkySamplesAtPoints = 16, kSkySamplesInImages = 1;

struct RenderOptions {
  std::uint32_t width = 0, height = 0;  ///< 0: the camera's
  std::uint32_t spp = 4;                ///< OS: eye rays per pixel
  std::uint32_t gather = 16;            ///< SR: gather rays per eye ray
  /// Adaptive oversampling: a pixel's eye rays double from spp up to this many while its
  /// standard error exceeds pixel_error (0, or at most spp: every pixel gets spp).
  std::uint32_t max_spp = 0;
  /// The adaptive target: a pixel's standard error of luminance over the larger of its
  /// luminance and the image's mean luminance.
  double pixel_error = 0.02;
  /// Adaptive with a time budget instead (> 0): rounds go on, the target halving when no
  /// pixel is above it, while the next round is expected to end within this many seconds
  /// of the start. The image then depends on the rounds done (RenderStats::rounds).
  double seconds = 0;
  std::uint32_t light_samples = 1;  ///< N of eq. 6: light samples per light evaluated
  /// A sky's (and its ground's) directions through the scene's portals per light sample
  /// (docs/DAYLIGHT.md, "Openings"): an Owen-scrambled (0,2)-net of this many over the
  /// portals, besides the sky's own sample; unused in a scene without portals. 0: the
  /// defaults, kPortalSamplesAtPoints for irradiance_at (a daylight factor within 1% at 4
  /// samples a point) and kPortalSamplesInImages for render (a pixel averages its samples').
  std::uint32_t portal_samples = 0;
  /// A sky's (and its ground's) directions from its own table per light sample: 1, the
  /// light sample's own; more, an Owen-scrambled (0,2)-net of this many, whose mean is the
  /// sample. 0: kSkySamplesAtPoints for irradiance_at (an unobstructed plane within 0.5%
  /// of its daylight at 4 samples a point under every sky), kSkySamplesInImages for render.
  std::uint32_t sky_samples = 0;
  LightChoice light_choice = LightChoice::Auto;
  PixelSamples pixel_samples = PixelSamples::OwenSobol;
  bool neighbours = true;
  bool direct = true, indirect = true;  ///< for tests and studies
  bool emission = true;                 ///< the emitted L0 the eye sees (off: reflected light only)
  std::uint32_t mirror_depth = 8;
  /// Shading normals at the eye hits from this crease angle in degrees (scene/normals.hpp):
  /// direct light's cosines and gather directions follow the interpolated normal where a
  /// triangle's neighbours meet it at less than this angle. 0: flat, every triangle its
  /// face normal. Triangles whose neighbours are coplanar shade flat either way.
  double crease_angle = 30.0;
  /// An element solution's L_A read linearly across each element from the per-vertex
  /// reconstruction (solution.hpp, smooth_radiance) instead of constant per element.
  bool smooth = false;
  /// Irradiance instead of radiance: each pixel E / pi at the first diffuse surface the
  /// eye sees (through mirrors, unattenuated): the same direct and gathered light with the
  /// surface's reflectance taken as 1 and its emission left out (Radiance's rtrace -i).
  /// pi times the pixel is W/m^2 per channel; photometry.hpp makes it lux.
  bool irradiance = false;
  unsigned threads = 1;
  std::uint64_t seed = 0;
  scene::Color background{};
  /// When set, the render counts its progress here (a tool may poll it).
  RenderProgress* progress = nullptr;
};

struct RenderStats {
  std::uint64_t pixels = 0, eye_rays = 0, shadow_rays = 0, gather_rays = 0;
  std::uint64_t samples = 0;                     ///< eye samples (pixel samples) in all
  std::uint32_t max_spp = 0;                     ///< the most samples a pixel got
  std::uint32_t rounds = 0;                      ///< adaptive rounds after the first pass
  LightChoice light_choice = LightChoice::Auto;  ///< the rule in effect (never Auto)
  double pixel_error = 0;                        ///< the adaptive target reached (with a time budget: the last one)
  /// The image's estimated relative RMSE: the root of the pixels' summed squared standard
  /// errors (of luminance, from their samples' spread; neighbour reuse not counted, so it
  /// overstates the indirect part's) over the root of their summed squared luminances.
  double estimated_error = 0;
  double seconds = 0;
};

struct RenderedImage {
  std::uint32_t width = 0, height = 0;
  std::vector<float> rgb;  ///< linear radiance, 3 floats per pixel, row 0 at the top
  RenderStats stats;
};

/// A point where irradiance is read (a work plane's grid point, a sensor): its position
/// and the normal of the plane it measures on (any length but zero).
struct IrradiancePoint {
  scene::Vec3 x, n;
};

/// The irradiance at a point, W/m^2 per channel: from the emitters directly, and by way of
/// the surfaces (indirect).
struct PointIrradiance {
  scene::Color direct, indirect;
  /// Of direct: what the skies send (seen directly, through panes) and their grounds: the
  /// daylight factor's sky component and the ground's part of its externally reflected one.
  scene::Color sky, ground;
  scene::Color total() const { return direct + indirect; }
};

/// The irradiance at each point as the gather pass computes it at a shading point, with the
/// reflectance taken as 1: direct light by the light choice (delta lights exact, area
/// lights by light_samples samples), indirect by gather rays into the solution; both the
/// mean over spp samples (eye samples at a pixel). The points need not lie on surfaces.
/// Deterministic for any thread count (point i depends on (seed, i)). progress->pixels
/// counts the points done. Throws std::invalid_argument for zero spp or light_samples, a
/// non-finite point or a zero normal, or a solution of another size.
std::vector<PointIrradiance> irradiance_at(const scene::Scene& scene, const scene::RayCaster& caster, const Solution& solution,
                                           std::span<const IrradiancePoint> points, const RenderOptions& options);

/// Daylight coefficients at points (docs/DAYLIGHT.md, "A year"), from a solution traced
/// with a sky basis (Solution::basis) of a scene whose light is a uniform sky and its
/// ground alone (scene::unit_sky_scene): per point and basis function k, the illuminance
/// (lx) per cd/m^2 of k's luminance that k brings directly (through the panes) and by way
/// of the surfaces (each element's constant radiance). An hour's illuminance is then
/// sum_k L_k (direct_k + indirect_k). irradiance_at's options, defaults and checks, and
/// the same samples; deterministic per point.
struct PointCoefficients {
  std::vector<double> direct, indirect;
};
std::vector<PointCoefficients> coefficients_at(const scene::Scene& scene, const scene::RayCaster& caster,
                                               const Solution& solution, std::span<const IrradiancePoint> points,
                                               const RenderOptions& options);

/// The sun's direct light at points (docs/DAYLIGHT.md, "A year"): per point i and sun j
/// (a unit direction towards it), at i * suns + j, the illuminance per lux of its direct
/// normal illuminance: the mean over samples directions of its disc (angular radius,
/// radians) of the cosine at the point times the panes' transmittance on the way (0 past
/// anything else). The scene's light plays no part (the solution only makes the estimator).
std::vector<float> sun_fractions_at(const scene::Scene& scene, const scene::RayCaster& caster, const Solution& solution,
                                    std::span<const IrradiancePoint> points, std::span<const scene::Vec3> suns,
                                    double angular_radius, std::uint32_t samples, unsigned threads);

/// The options a render through camera runs with (its size where none is given). Throws
/// std::invalid_argument naming the option that cannot be rendered, or scene::SceneError
/// for a camera that cannot form an image.
RenderOptions checked_options(const RenderOptions& options, const scene::Camera& camera);

/// Throws std::invalid_argument for a solution of another size and as checked_options does.
RenderedImage render(const scene::Scene& scene, const scene::RayCaster& caster, const Solution& solution,
                     const scene::Camera& camera, const RenderOptions& options);

}  // namespace qmcrad::solver
