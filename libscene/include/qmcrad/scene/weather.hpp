#pragma once
// A year of weather (docs/DAYLIGHT.md, "A year"): EnergyPlus weather files (.epw) and
// Radiance's (.wea), read into the site and 8760 hours of direct normal and diffuse
// horizontal light, each with the time its sky is taken at.
//
// The hour convention. An EPW row of hour h (1 to 24) holds what was measured in the hour
// ending at h:00 local standard time; its sky is taken at the middle of that hour,
// h - 0.5 (as Radiance's epw2wea writes it). A WEA row gives that time itself (hours
// since midnight, local standard time). The year is one without a leap day: 365 days of
// 24 hours, hour 1 ending at 01:00 on 1 January; a file of other hours is refused.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "qmcrad/scene/daylight.hpp"
#include "qmcrad/scene/error.hpp"

namespace qmcrad::scene {

/// Hours in the year the files hold.
inline constexpr std::size_t kHoursPerYear = 8760;

struct WeatherHour {
  int year = 0;  ///< the row's year (EPW; a typical year's months come from several); 0: not given (WEA)
  int month = 1, day = 1;
  double hours = 0.5;  ///< local standard time of its sky, hours since midnight (EPW: its hour - 0.5)
  /// The hour's means: the sun's light on a plane facing it and the sky's on a horizontal
  /// plane, in W/m^2 (an EPW's fields 15 and 16; a WEA of units 1 or 2) and in lx (an
  /// EPW's fields 18 and 19 where not missing; a WEA of units 3). Each pair is given
  /// whole or not at all, and one of them always.
  std::optional<double> direct_normal_irradiance, diffuse_horizontal_irradiance;
  std::optional<double> direct_normal_illuminance, diffuse_horizontal_illuminance;
  std::size_t line = 0;  ///< the row's line in the file
};

struct Weather {
  std::string file;
  std::string place;               ///< the file's name of the place (EPW: city, region, country)
  Site site;                       ///< latitude, longitude, time zone and elevation (up and north: the defaults)
  std::vector<WeatherHour> hours;  ///< kHoursPerYear, in order
  Diagnostics warnings;            ///< e.g. direct light with the sun below the horizon
};

/// Reads an .epw or a .wea file (by its extension). Throws SceneError naming the file and
/// line: Unreadable for a missing or binary file or a truncated header; Invalid for a
/// wrong field count, a value that is not a number or out of range, a missing
/// irradiance, a leap day, an hour out of order, or a year of other than 8760 hours.
Weather read_weather(const std::string& path);

/// The day of the year (1 to 365) of a month and day of a year without a leap day; 0 for
/// no such date.
int day_of_year_no_leap(int month, int day);

}  // namespace qmcrad::scene
