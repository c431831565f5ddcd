#pragma once
// Where a scene stands on the Earth and when (docs/DAYLIGHT.md): the site, a local standard
// time, the sun's position, and the directions of the sky in the scene's own coordinates.

#include <limits>
#include <optional>
#include <string>

#include "qmcrad/scene/geometry.hpp"

namespace qmcrad::scene {

/// A building's site (a scene file's [site]).
struct Site {
  double latitude = 0;   ///< degrees, north positive, in [-90, 90]
  double longitude = 0;  ///< degrees, east positive, in [-180, 180]
  double time_zone = 0;  ///< hours east of UTC of the local standard time (no daylight saving), in [-18, 18]
  double elevation = 0;  ///< metres above sea level
  Vec3 up{0, 1, 0};      ///< the zenith, in the scene (unit)
  Vec3 north{0, 0, -1};  ///< the direction of north in the scene (unit, at right angles to up)
  friend bool operator==(const Site&, const Site&) = default;
};

/// An opening through which a room sees the sky (a scene file's [[portals]]): a rectangle,
/// corner and its edges u and v at right angles. The gather pass samples the sky and the
/// ground through it (docs/DAYLIGHT.md, "Openings"), as well as over the whole hemisphere:
/// give one over each window (the glazing, or the hole) of a room lit by daylight.
struct Portal {
  std::string name;
  Vec3 corner{}, u{}, v{};
  std::string where;  ///< where it was given, for messages ("scene.toml:12")
  friend bool operator==(const Portal&, const Portal&) = default;
};

/// A local standard time (the site's time zone, no daylight saving): a civil date of the
/// Gregorian calendar and the hours since its midnight, in [0, 24].
struct LocalTime {
  int year = 2000, month = 1, day = 1;
  double hours = 12;
  friend bool operator==(const LocalTime&, const LocalTime&) = default;
};

/// The sun's position seen from a site: geometric (no refraction), topocentric.
struct SunPosition {
  double altitude_deg = 0;  ///< above the horizon (negative: below it)
  double azimuth_deg = 0;   ///< clockwise from north seen from above: east 90, south 180, in [0, 360)
  double distance_au = 1;   ///< the Earth's distance from the sun (astronomical units)
};

/// The sun's position at a site at a local standard time by the solar position algorithm
/// of Reda and Andreas (NREL, 2004; 0.0003 degrees from -2000 to 6000), geometric.
/// delta_t is TT - UT in seconds; the default (NaN) takes the polynomials of Espenak and
/// Meeus (2006) for the year. Throws std::invalid_argument for a date or a site out of range.
SunPosition sun_position(const Site& site, const LocalTime& time, double delta_t = std::numeric_limits<double>::quiet_NaN());

/// The unit direction in the scene towards a position of altitude and azimuth (degrees)
/// at the site: cos(alt) (cos(az) north + sin(az) east) + sin(alt) up, east = north x up.
Vec3 sky_direction(const Site& site, double altitude_deg, double azimuth_deg);
/// The altitude and azimuth (degrees) of the unit scene direction w at the site.
void altitude_azimuth(const Site& site, const Vec3& w, double& altitude_deg, double& azimuth_deg);

class Scene;
/// The daylight factor's reference, E_h (lx): the sky's illuminance on an unobstructed
/// horizontal plane, where all of the scene's light is one sky (with its ground: no sun,
/// no other light source, no emitting surface); none otherwise. The daylight factor of a
/// point is then 100 E / E_h (%).
std::optional<double> daylight_factor_reference(const Scene& scene);

/// Whether year-month-day is a date of the Gregorian calendar.
bool valid_date(int year, int month, int day);
/// TT - UT (seconds) in the middle of a year, by Espenak and Meeus's polynomials.
double delta_t_estimate(double year);

}  // namespace qmcrad::scene
