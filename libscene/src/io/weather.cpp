// Weather files: EnergyPlus's EPW and Radiance's WEA (weather.hpp). Every value keeps its
// line for messages.

#include "qmcrad/scene/weather.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string_view>

#include "../text.hpp"

namespace qmcrad::scene {

using detail::invalid;
using detail::unreadable;

namespace {

constexpr int kDaysIn[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
const char* const kMonths[12] = {"January", "February", "March",     "April",   "May",      "June",
                                 "July",    "August",   "September", "October", "November", "December"};

// The expected month, day and hour (1 to 24, the hour ending then) of the year's hour k (0-based).
struct YearHour {
  int month, day, hour;
};
YearHour year_hour(std::size_t k) {
  int day = static_cast<int>(k / 24), month = 0;
  while (day >= kDaysIn[month]) day -= kDaysIn[month++];
  return {month + 1, day + 1, static_cast<int>(k % 24) + 1};
}

std::string date_text(int month, int day) {
  return std::to_string(day) + " " + (month >= 1 && month <= 12 ? kMonths[month - 1] : "month " + std::to_string(month));
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> fields_of(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    out.push_back(trim(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start)));
    if (comma == std::string_view::npos) return out;
    start = comma + 1;
  }
}

bool blank(std::string_view s) { return trim(s).empty(); }

// A number in [lo, hi], or an error naming what it is.
double number_in(std::string_view token, const Location& where, const std::string& what, double lo, double hi) {
  const double v = detail::parse_double(token, where, what);
  if (v < lo || v > hi)
    throw invalid(
        where, what + " " + std::string(token) + " is outside " + detail::format_number(lo) + " to " + detail::format_number(hi));
  return v;
}

int whole(std::string_view token, const Location& where, const std::string& what) {
  return static_cast<int>(detail::parse_integer(token, where, what));
}

// The row that must be the year's hour k: its month, day and hour checked against it.
void check_order(std::size_t k, int month, int day, int hour, const Location& where) {
  if (month == 2 && day == 29)
    throw invalid(where,
                  "29 February: the year is read as 365 days of 24 hours, without a leap day (take the day out, "
                  "as EnergyPlus does for a typical year)");
  if (month < 1 || month > 12) throw invalid(where, "month " + std::to_string(month) + " is not 1 to 12");
  if (day < 1 || day > kDaysIn[month - 1])
    throw invalid(where, "day " + std::to_string(day) + " of " + kMonths[month - 1] + " does not exist");
  if (k >= kHoursPerYear)
    throw invalid(where, "more than " + std::to_string(kHoursPerYear) + " hours: a year is " + std::to_string(kHoursPerYear) +
                             " (hourly rows only)");
  const YearHour e = year_hour(k);
  if (month == e.month && day == e.day && hour == e.hour) return;
  if (k > 0) {
    const YearHour before = year_hour(k - 1);
    if (month == before.month && day == before.day && hour == before.hour)
      throw invalid(where, "a second row for hour " + std::to_string(hour) + " of " + date_text(month, day) +
                               ": only hourly files are read (one row an hour)");
  }
  const bool later = month > e.month || (month == e.month && (day > e.day || (day == e.day && hour > e.hour)));
  throw invalid(where, "hour " + std::to_string(hour) + " of " + date_text(month, day) + " where hour " + std::to_string(e.hour) +
                           " of " + date_text(e.month, e.day) + " (the year's hour " + std::to_string(k + 1) + ") is due: " +
                           (later ? "hours are missing before it (a year has every hour, the nights' too)"
                                  : "the rows must be the year's hours in order"));
}

void check_count(const Weather& w, std::size_t last_line) {
  if (w.hours.size() != kHoursPerYear)
    throw invalid({w.file, last_line},
                  "the file ends after " + std::to_string(w.hours.size()) + " hours: a year is " + std::to_string(kHoursPerYear));
}

// EPW: LOCATION, seven more header records up to DATA PERIODS, then a row an hour
// (year, month, day, hour, minute, flags, then the values: field 15 the direct normal
// irradiance, 16 the diffuse horizontal, 18 and 19 the illuminances; 35 fields in all).
Weather read_epw(const std::string& path, std::string_view text) {
  Weather w;
  w.file = path;
  const std::vector<detail::Line> lines = detail::split_lines(text);
  if (lines.empty() || !trim(lines[0].text).starts_with("LOCATION"))
    throw unreadable({path, 1}, "not an EPW file: its first line is not a LOCATION record");
  const std::vector<std::string_view> loc = fields_of(lines[0].text);
  const Location l1{path, lines[0].number};
  if (loc.size() < 10)
    throw invalid(l1, "the LOCATION record has " + std::to_string(loc.size()) +
                          " fields: it needs 10 (city, region, country, source, station, latitude, longitude, time zone, "
                          "elevation)");
  for (std::size_t k = 1; k <= 3; ++k)
    if (!loc[k].empty() && loc[k] != "-") w.place += (w.place.empty() ? "" : ", ") + std::string(loc[k]);
  w.site.latitude = number_in(loc[6], l1, "latitude", -90, 90);
  w.site.longitude = number_in(loc[7], l1, "longitude", -180, 180);
  w.site.time_zone = number_in(loc[8], l1, "time zone", -12, 14);
  w.site.elevation = number_in(loc[9], l1, "elevation", -1000, 9000);
  std::size_t first = 0;
  for (std::size_t k = 1; k < lines.size() && k < 16 && !first; ++k) {
    if (!trim(lines[k].text).starts_with("DATA PERIODS")) continue;
    const std::vector<std::string_view> f = fields_of(lines[k].text);
    const Location at{path, lines[k].number};
    if (f.size() < 3) throw invalid(at, "the DATA PERIODS record has no records-per-hour field");
    const int per_hour = whole(f[2], at, "records per hour");
    if (per_hour != 1)
      throw invalid(at, std::to_string(per_hour) + " records an hour: only hourly files are read (one row an hour)");
    first = k + 1;
  }
  if (!first) throw unreadable({path, 1}, "no DATA PERIODS record in the header: not an EPW file, or its header is cut");
  std::size_t last_line = lines.back().number;
  for (std::size_t k = first; k < lines.size(); ++k) {
    if (blank(lines[k].text)) continue;
    const Location at{path, lines[k].number};
    last_line = at.line;
    const std::vector<std::string_view> f = fields_of(lines[k].text);
    if (f.size() < 19)
      throw invalid(at, std::to_string(f.size()) + " fields: an EPW data row has 35 (qmcrad reads the first 19)");
    WeatherHour h;
    h.line = at.line;
    h.year = whole(f[0], at, "year");
    h.month = whole(f[1], at, "month");
    h.day = whole(f[2], at, "day");
    const int hour = whole(f[3], at, "hour");
    if (hour < 1 || hour > 24) throw invalid(at, "hour " + std::to_string(hour) + " is not 1 to 24 (the hour ending then)");
    check_order(w.hours.size(), h.month, h.day, hour, at);
    h.hours = hour - 0.5;
    // Irradiances: 9999 and above is missing; an hour's light must be known.
    auto irradiance = [&](std::size_t field, const char* what) {
      const double v = detail::parse_double(f[field], at, what);
      if (v >= 9999)
        throw invalid(at, std::string(what) + " (field " + std::to_string(field + 1) + ") is missing (" + std::string(f[field]) +
                              "): every hour's light must be known");
      if (v < 0) throw invalid(at, std::string(what) + " " + std::string(f[field]) + " is negative");
      return v;
    };
    h.direct_normal_irradiance = irradiance(14, "direct normal irradiance");
    h.diffuse_horizontal_irradiance = irradiance(15, "diffuse horizontal irradiance");
    // Illuminances: 999999 and above is missing; the pair is kept when both are given.
    auto illuminance = [&](std::size_t field, const char* what) -> std::optional<double> {
      const double v = detail::parse_double(f[field], at, what);
      if (v >= 999999) return std::nullopt;
      if (v < 0) throw invalid(at, std::string(what) + " " + std::string(f[field]) + " is negative");
      return v;
    };
    const auto dn = illuminance(17, "direct normal illuminance"), dh = illuminance(18, "diffuse horizontal illuminance");
    if (dn && dh) {
      h.direct_normal_illuminance = dn;
      h.diffuse_horizontal_illuminance = dh;
    }
    w.hours.push_back(h);
  }
  check_count(w, last_line);
  return w;
}

// WEA: place, latitude (north), longitude and time_zone (degrees west: the standard
// meridian), site_elevation, weather_data_file_units (1: direct normal and diffuse
// horizontal irradiance, 2: direct horizontal and diffuse horizontal irradiance, 3: direct
// normal and diffuse horizontal illuminance), then "month day hours direct diffuse" rows.
Weather read_wea(const std::string& path, std::string_view text) {
  Weather w;
  w.file = path;
  const std::vector<detail::Line> lines = detail::split_lines(text);
  static const char* const kKeys[6] = {"place",     "latitude",       "longitude",
                                       "time_zone", "site_elevation", "weather_data_file_units"};
  std::size_t k = 0;
  double values[6] = {};
  for (int key = 0; key < 6; ++key) {
    while (k < lines.size() && blank(lines[k].text)) ++k;
    if (k == lines.size())
      throw unreadable({path, lines.empty() ? 0 : lines.back().number},
                       std::string("truncated header: the file ends before its ") + kKeys[key] + " line");
    const Location at{path, lines[k].number};
    const std::string_view line = trim(lines[k].text);
    const std::string_view name = line.substr(0, line.find_first_of(" \t"));
    if (name != kKeys[key])
      throw(k == 0 ? unreadable(at, "not a WEA file: its first line is not 'place NAME'")
                   : invalid(at, "'" + std::string(name) + "' where the header's " + kKeys[key] + " line is due"));
    const std::string_view rest = trim(line.substr(name.size()));
    if (key == 0) {
      w.place = std::string(rest);
    } else {
      static const double kLo[6] = {0, -90, -180, -210, -1000, 1}, kHi[6] = {0, 90, 180, 180, 9000, 3};
      values[key] = number_in(rest, at, kKeys[key], kLo[key], kHi[key]);
    }
    ++k;
  }
  w.site.latitude = values[1];
  w.site.longitude = -values[2];       // degrees west in the file
  w.site.time_zone = -values[3] / 15;  // the standard meridian, degrees west
  w.site.elevation = values[4];
  const double units = values[5];
  if (units != std::floor(units)) throw invalid({path, lines[k - 1].number}, "weather_data_file_units must be 1, 2 or 3");
  std::size_t last_line = k ? lines[k - 1].number : 0;
  std::vector<std::string_view> tok;
  for (; k < lines.size(); ++k) {
    if (blank(lines[k].text)) continue;
    const Location at{path, lines[k].number};
    last_line = at.line;
    detail::tokens(lines[k].text, tok);
    if (tok.size() != 5)
      throw invalid(at, std::to_string(tok.size()) + " values: a WEA row has 5 (month, day, hours, direct, diffuse)");
    WeatherHour h;
    h.line = at.line;
    h.month = whole(tok[0], at, "month");
    h.day = whole(tok[1], at, "day");
    h.hours = detail::parse_double(tok[2], at, "hours");
    // The hour ending at ceil(hours) (hours in [h - 1, h]; an hour's middle, as epw2wea writes it).
    const YearHour due = year_hour(std::min(w.hours.size(), kHoursPerYear - 1));
    const int hour = (h.hours >= due.hour - 1 && h.hours <= due.hour) ? due.hour : static_cast<int>(std::ceil(h.hours));
    check_order(w.hours.size(), h.month, h.day, hour, at);
    const double dir = detail::parse_double(tok[3], at, "direct value"), dif = detail::parse_double(tok[4], at, "diffuse value");
    if (dir < 0 || dif < 0) throw invalid(at, "a negative direct or diffuse value");
    if (units == 3) {
      h.direct_normal_illuminance = dir;
      h.diffuse_horizontal_illuminance = dif;
    } else {
      h.direct_normal_irradiance = dir;  // units 2: horizontal, divided by sin(altitude) below
      h.diffuse_horizontal_irradiance = dif;
    }
    w.hours.push_back(h);
  }
  check_count(w, last_line);
  if (units == 2) {
    // Direct horizontal to direct normal at the sun of each hour (a year without a leap
    // day: 2025's calendar), as Radiance's gendaymtx does; at or below the horizon kept.
    for (WeatherHour& h : w.hours) {
      const SunPosition p = sun_position(w.site, {2025, h.month, h.day, h.hours});
      const double s = std::sin(p.altitude_deg * std::numbers::pi / 180);
      if (s > 1e-6) h.direct_normal_irradiance = *h.direct_normal_irradiance / s;
    }
  }
  return w;
}

}  // namespace

int day_of_year_no_leap(int month, int day) {
  if (month < 1 || month > 12 || day < 1 || day > kDaysIn[month - 1]) return 0;
  int d = day;
  for (int m = 0; m + 1 < month; ++m) d += kDaysIn[m];
  return d;
}

Weather read_weather(const std::string& path) {
  const std::string ext = detail::extension(path);
  if (ext != ".epw" && ext != ".wea")
    throw unreadable({path, 0}, "not a weather file qmcrad reads: an EnergyPlus .epw or a Radiance .wea");
  const std::string content = detail::read_file(path);
  const std::string_view text = detail::require_text(content, path, ext == ".epw" ? "EPW" : "WEA");
  return ext == ".epw" ? read_epw(path, text) : read_wea(path, text);
}

}  // namespace qmcrad::scene
