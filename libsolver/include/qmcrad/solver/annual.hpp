#pragma once
// A year of daylight at points (docs/DAYLIGHT.md, "A year"): from a daylight-coefficient
// solution (a pass with a sky basis over the unit sky's scene) and a weather file, every
// hour's illuminance as a weighted sum, and the annual metrics of IES LM-83 and EN 17037.
//
// An hour's light at a point: sum_k L_k direct_k (the sky's patches and the ground seen
// through the panes, L_k the hour's patch luminances), plus sum_k L'_k indirect_k (what
// the surfaces reflect: L' is L with the sun's light added, E_dn times the functions of
// the corners of the hour's cell of the basis's sun-path grid, bilinearly (a basis without
// suns: a uniform patch of E_dn / its solid angle in the patch that holds it), plus the
// sun's direct light exactly: its
// direct normal illuminance times the point's sun fraction toward the hour's sun (a
// shadow test through the panes over its disc).

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "qmcrad/scene/ray_caster.hpp"
#include "qmcrad/scene/scene.hpp"
#include "qmcrad/scene/sky_patches.hpp"
#include "qmcrad/scene/weather.hpp"
#include "qmcrad/solver/render.hpp"
#include "qmcrad/solver/solution.hpp"

namespace qmcrad::solver {

struct AnnualOptions {
  RenderOptions render;             ///< the coefficients' gather (irradiance_at's options and defaults)
  double ground_reflectance = 0.2;  ///< the ground's, lit by each hour's sky and sun
  std::uint32_t sun_samples = 16;   ///< directions over the sun's disc per point and hour
  int patch_samples = 0;            ///< per patch side for its mean luminance; 0: 8 / MF, at least 2
};

struct AnnualIlluminance {
  std::size_t points = 0;
  /// lx per point and hour of the year, point-major (point i, hour h at i * 8760 + h):
  /// all of the light, and the sun's direct light alone (ASE's).
  std::vector<float> total, direct_sun;
  /// Hours whose direct light came with the sun below the horizon (left out).
  std::size_t sun_below = 0;
  std::size_t lit_hours = 0;  ///< hours with a sky (the diffuse value above 0)
  std::size_t sun_hours = 0;  ///< of them, with a sun above the horizon and direct light
  /// Per hour of the year, the sky's diffuse horizontal illuminance (lx; 0 dark): what
  /// EN 17037's daylight hours are ranked by.
  std::vector<float> diffuse_horizontal;
  /// With blinds (with_blinds): per point and hour, as total, 1 where the point's area had
  /// them closed; empty without.
  std::vector<std::uint8_t> closed;
};

/// IES LM-83's operable blinds: in an hour when more than share of an area's points get
/// direct sun above level lx (with the blinds open), the area's blinds close and its points
/// take the closed state's light.
struct BlindsRule {
  double level = 1000;  ///< lx of direct sun alone
  double share = 0.02;  ///< of the area's points
};
/// The points of an area (a grid): [first, first + count).
struct PointRange {
  std::size_t first = 0, count = 0;
};
/// The year with blinds from the year with them open and with them closed (the same
/// points; the closed state's scene is the open one's with its blinds drawn): each area's
/// points take the closed year's total in the hours the rule closes its blinds, the open
/// one's otherwise; the direct sun stays the open year's (ASE is without blinds, as LM-83
/// defines it). Throws std::invalid_argument for years of other points or areas beyond them.
AnnualIlluminance with_blinds(const AnnualIlluminance& open, const AnnualIlluminance& closed, std::span<const PointRange> areas,
                              const BlindsRule& rule = {});

/// The year at points: scene the unit sky's (scene::unit_sky_scene), solution its
/// daylight-coefficient solution, weather's hours and site (the scene's up and north
/// placing them). Throws std::invalid_argument for a solution without a basis, one whose
/// suns are not on a sun-path grid, or one of another scene.
AnnualIlluminance annual_illuminance(const scene::Scene& scene, const scene::RayCaster& caster, const Solution& solution,
                                     std::span<const IrradiancePoint> points, const scene::Weather& weather,
                                     const AnnualOptions& options);
/// One hour's illuminance (lx) per point from the same (hour 0 to 8759).
std::vector<double> hour_illuminance(const AnnualIlluminance& year, std::size_t hour);

/// The occupied hours: those whose sky's time (the hour's middle, local standard time)
/// lies in [from, to) hours (LM-83's 08:00 to 18:00: 10 hours a day, 3650 a year).
struct Schedule {
  double from = 8, to = 18;
};

struct AnnualThresholds {
  double da = 300;                        ///< lx: daylight autonomy's (and sDA's) level
  double sda_share = 0.5;                 ///< of the occupied hours a point must be at the level for sDA
  double ase = 1000;                      ///< lx of direct sun alone
  double ase_hours = 250;                 ///< occupied hours above it beyond which a point counts for ASE
  double udi_low = 100, udi_high = 3000;  ///< lx: useful daylight illuminance's band
};

struct PointMetrics {
  double da = 0;                                        ///< share of the occupied hours at or above the DA level
  double ase_hours = 0;                                 ///< occupied hours whose direct sun is above the ASE level
  double udi_below = 0, udi_useful = 0, udi_above = 0;  ///< shares of the occupied hours below, in, above the band
  double mean = 0;                                      ///< mean illuminance over the occupied hours, lx
  double closed_hours = 0;                              ///< occupied hours with the blinds closed (with_blinds)
};

/// EN 17037's daylight provision through vertical and inclined openings, by its
/// illuminance method: at each level a target illuminance over half of the points and a
/// minimum over 95% of them, each for at least half of the daylight hours (the 4380 hours
/// of the year with the most diffuse horizontal light; all the lit hours where fewer).
struct En17037 {
  static constexpr double kTarget[3] = {300, 500, 750};   ///< lx, the minimum, medium and high levels
  static constexpr double kMinimum[3] = {100, 300, 500};  ///< lx, over 95% of the points
  std::size_t daylight_hours = 0;
  std::array<double, 3> target_share{};   ///< per level, the daylight hours' share with half the points at its target
  std::array<double, 3> minimum_share{};  ///< and with 95% of them at its minimum
  int level = 0;                          ///< the highest level met (1 minimum, 2 medium, 3 high), 0 none
};

struct AnnualMetrics {
  std::vector<PointMetrics> points;
  En17037 en17037;
  std::size_t occupied_hours = 0;
  double sda = 0;  ///< share of the points whose DA is at least sda_share (sDA 300/50%)
  double ase = 0;  ///< share of the points above the ASE level for more than ase_hours (ASE 1000,250h)
  double udi_below = 0, udi_useful = 0, udi_above = 0, mean = 0;  ///< the points' means
  double closed_hours = 0;                                        ///< the points' mean occupied hours with blinds closed
};

/// The metrics of a year (every point an equal share of the area, as a grid's are).
/// Throws std::invalid_argument for a schedule with no occupied hour.
AnnualMetrics annual_metrics(const AnnualIlluminance& year, const scene::Weather& weather, const Schedule& schedule = {},
                             const AnnualThresholds& thresholds = {});

}  // namespace qmcrad::solver
