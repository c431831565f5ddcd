#pragma once
// The sky vault in patches (docs/DAYLIGHT.md, "A year"): Reinhart's subdivision of the
// Tregenza sky, laid out as Radiance's reinhartb.cal and gendaymtx lay it out, and a year
// of skies from a weather file as patch luminances.
//
// Layout (MF m >= 1). Rows of height alpha = 90 / (7m + 1/2) degrees from the horizon up,
// 7m of them, row r holding m times (30, 30, 24, 24, 18, 12, 6)[r / m] patches, and a
// cap of half a row about the zenith: 144 m^2 + 1 patches (MF 1: Tregenza's 145). A row's
// patches are equal in azimuth, the first centred on north, the others following
// clockwise seen from above (east next). The basis a daylight-coefficient solution keeps
// numbers the ground 0 and patch p as p + 1, as Radiance's sky vectors do.

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include "qmcrad/scene/daylight.hpp"
#include "qmcrad/scene/scene.hpp"
#include "qmcrad/scene/weather.hpp"

namespace qmcrad::scene {

class SkyPatches {
 public:
  /// MF 1 to 16; throws std::invalid_argument otherwise.
  explicit SkyPatches(int mf = 1);
  int mf() const { return mf_; }
  /// The patches above the horizon, 144 mf^2 + 1.
  std::size_t size() const { return first_.back(); }
  /// The patch holding the direction of altitude and azimuth (degrees; azimuth clockwise
  /// from north, any value); -1 below the horizon (altitude < 0).
  int patch_of(double altitude_deg, double azimuth_deg) const;
  /// A patch's bounds in degrees: altitude [alt_lo, alt_hi], azimuth [az_lo, az_hi]
  /// (az_lo < 0 for a row's first patch, which straddles north; the cap: 0 to 360).
  struct Bounds {
    double alt_lo, alt_hi, az_lo, az_hi;
  };
  Bounds bounds(int p) const;
  /// The centre: the middle of its altitudes and azimuths (the cap's: the zenith).
  void centre(int p, double& altitude_deg, double& azimuth_deg) const;
  /// The solid angle (sr): the patches' sum to 2 pi.
  double solid_angle(int p) const;
  /// The integral over the patch of cos Z (sr): what it brings a horizontal plane per
  /// unit of radiance; the patches' sum to pi.
  double cosine_integral(int p) const;

 private:
  int mf_;
  double alpha_;                    // row height, radians
  std::vector<int> per_row_;        // patches per row, the cap last (1)
  std::vector<std::size_t> first_;  // first patch of each row, and the total
};

/// One hour of a year of skies: the sun's place, and the Perez sky of the hour's light as
/// Radiance's gendaymtx makes it: from the irradiances through the 1990 efficacies (or
/// the illuminances where a file gives those alone), with the sun held at the horizon for
/// the sky's shape when it is below it (its direct light then left out).
struct HourSky {
  bool dark = true;                           ///< no light this hour (night: the diffuse value 0)
  double altitude_deg = 0, azimuth_deg = 0;   ///< the sun's, at the hour's time
  std::array<double, 5> perez{};              ///< the sky's coefficients a to e
  double diffuse_horizontal_illuminance = 0;  ///< lx, the sky's on an unobstructed horizontal plane
  double direct_normal_illuminance = 0;       ///< lx, the sun's; 0 with the sun below the horizon
};

/// The year's skies of a weather file at a site (the file's latitude, longitude and time
/// zone; up and north the scene's). Hours whose direct light comes with the sun below
/// the horizon are counted in *sun_below (their direct light left out, as gendaymtx does).
std::vector<HourSky> year_skies(const Weather& weather, std::size_t* sun_below = nullptr);

/// The sky light of an hour at a site (a Perez sky of white light with its ground of
/// reflectance rho), and its sun (Kind::Sun, angular diameter 0.533 degrees) where the sun
/// is up and bright; a Scene derives their scales as for a scene file's.
Light hour_sky_light(const HourSky& hour, const Site& site, double ground_reflectance);
std::optional<Light> hour_sun_light(const HourSky& hour, const Site& site);

/// A daylight-coefficient solution's scene (docs/DAYLIGHT.md, "A year"): the scene's
/// geometry, materials and portals lit by a uniform sky of 1 cd/m^2 (white) and a ground
/// of the same below its horizon, alone: its light sources and its surfaces' emission left
/// out. *left_out, when given, counts what was. suns: besides, a sun (0.533 degrees) of
/// sun_lx direct normal illuminance towards each (unit directions), named "sun 0", "sun 1",
/// ... Throws std::invalid_argument for a scene without a [site] (its up and north place
/// the patches).
Scene unit_sky_scene(const Scene& scene, std::size_t* left_out = nullptr, const std::vector<Vec3>& suns = {}, double sun_lx = 1);

/// Sun positions over the year's sun path at a latitude, on a grid (docs/DAYLIGHT.md, "A
/// year"): where a daylight-coefficient solution places its suns, and how an hour's sun is
/// made of them. Rows of the sun's declination delta, `rows` of them equally spaced from
/// -kMaxDeclination to +kMaxDeclination (the solstices the first and last), and, at a
/// latitude with polar days and nights, besides, a row at each declination where they
/// begin (there the hour angle of sunrise stops changing smoothly with the declination);
/// columns of u = omega / omega_0(delta) equally spaced from -1 to 1: omega the hour angle
/// (0 at noon, positive after it), omega_0 the hour angle at which a sun of declination
/// delta stands kLowestAltitude above the horizon. A sun of any hour lies in one cell, and
/// is made of its corners bilinearly in (delta, u): the grid follows the sun's path, so no
/// hour falls outside it (the sun of the solstices included), and a weight is linear in
/// where the sun is. Nodes not above the horizon (polar nights) have no sun.
class SunPathGrid {
 public:
  static constexpr double kMaxDeclination = 23.5;  ///< degrees: the Earth's tilt, 23.44, and a margin for refraction
  static constexpr double kLowestAltitude = 0.5;   ///< degrees: the columns' ends at sunrise and sunset
  /// rows and columns 2 to 1000, a latitude (degrees north) within 89.9; throws
  /// std::invalid_argument otherwise.
  SunPathGrid(int rows, int columns, double latitude);
  SunPathGrid() = default;
  int asked_rows() const { return asked_rows_; }  ///< the equally spaced rows, without the polar ones
  int rows() const { return static_cast<int>(declinations_.size()); }
  int columns() const { return columns_; }
  double latitude() const { return latitude_; }
  std::size_t size() const { return declinations_.size() * static_cast<std::size_t>(columns_); }
  /// Node (r, c)'s sun (degrees; azimuth clockwise from north); false where it is not above
  /// the horizon.
  bool node(int r, int c, double& altitude_deg, double& azimuth_deg) const;
  /// The nodes (r * columns + c) and weights (summing to 1) that make a sun at this altitude
  /// and azimuth: the corners of its cell (declinations and u beyond the grid's taken at its
  /// edge).
  std::array<std::pair<std::size_t, double>, 4> weights(double altitude_deg, double azimuth_deg) const;

 private:
  int asked_rows_ = 0, columns_ = 0;
  double latitude_ = 0;
  std::vector<double> declinations_;  // the rows', degrees, ascending
};
/// The unit sky's luminance (cd/m^2): the radiance it stands for per basis function.
inline constexpr double kUnitSkyLuminance = 1;

/// The sky's patch luminances of an hour (cd/m^2): per basis index, the ground's (0) and
/// each patch's mean over its solid angle (samples x samples cells of equal solid angle a
/// patch), of the sky light as hour_sky_light makes it. The sun is not in them.
std::vector<double> patch_luminances(const HourSky& hour, const Site& site, double ground_reflectance, const SkyPatches& patches,
                                     int samples = 8);
/// The directions patch_luminances averages over (samples x samples a patch, patch by
/// patch, in the site's frame): the same for every hour, made once for a year.
struct PatchSamples {
  int samples = 0;
  std::vector<Vec3> directions;
};
PatchSamples patch_samples(const Site& site, const SkyPatches& patches, int samples);
/// The same as above over directions made for these patches at this site.
std::vector<double> patch_luminances(const HourSky& hour, const Site& site, double ground_reflectance, const SkyPatches& patches,
                                     const PatchSamples& directions);

}  // namespace qmcrad::scene
