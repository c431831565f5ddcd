// Weather files and the year's skies (scene/weather.hpp, scene/sky_patches.hpp). The years
// are written by the tests themselves (a year of rows is 700 kB): a valid one, and each
// broken file as that year with one thing wrong.

#include "qmcrad/scene/weather.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "qmcrad/scene/photometry.hpp"
#include "qmcrad/scene/sky.hpp"
#include "qmcrad/scene/sky_patches.hpp"

namespace sc = qmcrad::scene;
using Kind = sc::SceneError::Kind;

namespace {

constexpr int kDays[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};

// The synthetic year's light in hour k (0-based) of the day: dark but from 07:00 to 18:00,
// a direct normal irradiance of 10 (hour + 1) W/m^2 and a diffuse of 100 + k mod 7; the
// illuminances given in every hour but those of k mod 5 == 0 (missing).
struct Row {
  int month, day, hour;
  double dn, dh;
};
std::vector<Row> year_rows() {
  std::vector<Row> rows;
  for (int m = 1; m <= 12; ++m)
    for (int d = 1; d <= kDays[m - 1]; ++d)
      for (int h = 1; h <= 24; ++h) {
        const bool day = h >= 8 && h <= 18;
        rows.push_back({m, d, h, day ? 10.0 * h : 0.0, day ? 100.0 + static_cast<double>(rows.size() % 7) : 0.0});
      }
  return rows;
}

std::string epw_row(const Row& r, std::size_t k) {
  std::ostringstream o;
  const bool lux = k % 5 != 0;
  // 35 fields: year, month, day, hour, minute, flags, 8 values, 15 DNI, 16 DHI, 17 global
  // lx, 18 DN lx, 19 DH lx, and 16 more.
  o << "2025," << r.month << "," << r.day << "," << r.hour << ",0,?9?9,5.0,1.0,80,101325,0,0,300,0," << r.dn << "," << r.dh
    << ",0," << (lux ? r.dn * 100 : 999999) << "," << (lux ? r.dh * 120 : 999999);
  for (int f = 19; f < 35; ++f) o << ",0";
  return o.str();
}

const char* const kEpwHeader =
    "LOCATION,Berlin,BE,DEU,Synthetic,103840,52.52,13.405,1.0,34.0\n"
    "DESIGN CONDITIONS,0\n"
    "TYPICAL/EXTREME PERIODS,0\n"
    "GROUND TEMPERATURES,0\n"
    "HOLIDAYS/DAYLIGHT SAVINGS,No,0,0,0\n"
    "COMMENTS 1,written by weather_test.cpp\n"
    "COMMENTS 2,\n"
    "DATA PERIODS,1,1,Data,Wednesday, 1/ 1,12/31\n";

// The header's 8 lines, then the rows: row k is on line 9 + k.
std::vector<std::string> epw_lines() {
  std::vector<std::string> lines;
  std::istringstream h(kEpwHeader);
  for (std::string l; std::getline(h, l);) lines.push_back(l);
  const std::vector<Row> rows = year_rows();
  for (std::size_t k = 0; k < rows.size(); ++k) lines.push_back(epw_row(rows[k], k));
  return lines;
}

std::vector<std::string> wea_lines(int units) {
  std::vector<std::string> lines = {"place Berlin_DEU",    "latitude 52.52",
                                    "longitude -13.405",   "time_zone -15",
                                    "site_elevation 34.0", "weather_data_file_units " + std::to_string(units)};
  for (const Row& r : year_rows()) {
    std::ostringstream o;
    o << r.month << " " << r.day << " " << r.hour - 0.5 << " " << r.dn << " " << r.dh;
    lines.push_back(o.str());
  }
  return lines;
}

std::string write(const std::string& name, const std::vector<std::string>& lines) {
  const std::string path = (std::filesystem::path(::testing::TempDir()) / name).string();
  std::ofstream out(path, std::ios::binary);
  for (const std::string& l : lines) out << l << "\r\n";  // EPW files are written with CRLF
  return path;
}

// The file name written with the lines given, changed.
using Change = std::function<void(std::vector<std::string>&)>;
std::string changed(const std::string& name, std::vector<std::string> lines, const Change& change) {
  change(lines);
  return write(name, lines);
}

void expect_error(const std::string& path, Kind kind, const std::vector<std::string>& parts) {
  try {
    (void)sc::read_weather(path);
    ADD_FAILURE() << path << " was read";
  } catch (const sc::SceneError& e) {
    EXPECT_EQ(e.kind(), kind) << e.what();
    for (const std::string& p : parts)
      EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what() << "\n  lacks: " << p;
  }
}

}  // namespace

// An EPW year: the site from LOCATION, every hour's sky at the middle of the hour ending
// at its time, the irradiances, and the illuminances where the file gives them.
TEST(Weather, ReadsAnEpwYear) {
  const sc::Weather w = sc::read_weather(write("year.epw", epw_lines()));
  EXPECT_EQ(w.place, "Berlin, BE, DEU");
  EXPECT_DOUBLE_EQ(w.site.latitude, 52.52);
  EXPECT_DOUBLE_EQ(w.site.longitude, 13.405);
  EXPECT_DOUBLE_EQ(w.site.time_zone, 1);
  EXPECT_DOUBLE_EQ(w.site.elevation, 34);
  ASSERT_EQ(w.hours.size(), sc::kHoursPerYear);
  const std::vector<Row> rows = year_rows();
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const sc::WeatherHour& h = w.hours[k];
    ASSERT_EQ(h.month, rows[k].month);
    ASSERT_EQ(h.day, rows[k].day);
    ASSERT_DOUBLE_EQ(h.hours, rows[k].hour - 0.5) << k;
    ASSERT_EQ(h.line, 9 + k);
    ASSERT_DOUBLE_EQ(*h.direct_normal_irradiance, rows[k].dn);
    ASSERT_DOUBLE_EQ(*h.diffuse_horizontal_irradiance, rows[k].dh);
    ASSERT_EQ(h.diffuse_horizontal_illuminance.has_value(), k % 5 != 0) << k;
    if (k % 5) {
      ASSERT_DOUBLE_EQ(*h.diffuse_horizontal_illuminance, rows[k].dh * 120);
    }
  }
  // 21 March, the hour ending at 13:00 (the year's hour 1909): its sky at 12:30.
  EXPECT_EQ(w.hours[1908].month, 3);
  EXPECT_EQ(w.hours[1908].day, 21);
  EXPECT_DOUBLE_EQ(w.hours[1908].hours, 12.5);
}

// A WEA year: longitude and the time zone's meridian in degrees west; units 1 are the
// irradiances, units 3 the illuminances.
TEST(Weather, ReadsAWeaYear) {
  const sc::Weather w = sc::read_weather(write("year.wea", wea_lines(1)));
  EXPECT_EQ(w.place, "Berlin_DEU");
  EXPECT_DOUBLE_EQ(w.site.longitude, 13.405);
  EXPECT_DOUBLE_EQ(w.site.time_zone, 1);
  ASSERT_EQ(w.hours.size(), sc::kHoursPerYear);
  const std::vector<Row> rows = year_rows();
  for (std::size_t k = 0; k < rows.size(); ++k) {
    ASSERT_DOUBLE_EQ(w.hours[k].hours, rows[k].hour - 0.5);
    ASSERT_DOUBLE_EQ(*w.hours[k].direct_normal_irradiance, rows[k].dn);
    ASSERT_FALSE(w.hours[k].diffuse_horizontal_illuminance);
  }
  const sc::Weather lux = sc::read_weather(write("lux.wea", wea_lines(3)));
  EXPECT_FALSE(lux.hours[100].diffuse_horizontal_irradiance);
  EXPECT_DOUBLE_EQ(*lux.hours[100].diffuse_horizontal_illuminance, rows[100].dh);
}

// Broken files: each refused naming its file and line, and what is wrong.
TEST(Weather, RefusesMalformedFiles) {
  const std::vector<std::string> year = epw_lines();
  auto epw = [&](const std::string& name, const Change& change) { return changed(name, year, change); };
  expect_error(epw("fields.epw", [](auto& l) { l[20] = "2025,1,1,12,0,?9,5"; }), Kind::Invalid,
               {"fields.epw:21:", "7 fields: an EPW data row has 35"});
  expect_error(epw("nan.epw", [](auto& l) { l[30].replace(l[30].find(",300,0,"), 7, ",300,0,abc"); }), Kind::Invalid,
               {"nan.epw:31:", "direct normal irradiance 'abc", "is not a number"});
  expect_error(epw("short.epw", [](auto& l) { l.pop_back(); }), Kind::Invalid,
               {"short.epw:8767:", "the file ends after 8759 hours: a year is 8760"});
  expect_error(epw("leap.epw",
                   [](auto& l) {
                     l[8 + 59 * 24] = epw_row({2, 29, 1, 0, 0}, 1);  // 1 March's first hour as 29 February's
                   }),
               Kind::Invalid, {"leap.epw:1425:", "29 February", "without a leap day"});
  expect_error(epw("order.epw", [](auto& l) { std::swap(l[8 + 100], l[8 + 101]); }), Kind::Invalid,
               {"order.epw:109:", "hour 6 of 5 January where hour 5 of 5 January (the year's hour 101) is due",
                "hours are missing before it"});
  expect_error(epw("back.epw", [](auto& l) { l[8 + 101] = l[8 + 99]; }), Kind::Invalid,
               {"back.epw:110:", "hour 4 of 5 January where hour 6 of 5 January", "the rows must be the year's hours in order"});
  expect_error(epw("missing.epw",
                   [](auto& l) {
                     l[8 + 12] = epw_row({1, 1, 13, 9999, 100}, 1);
                   }),
               Kind::Invalid, {"missing.epw:21:", "direct normal irradiance (field 15) is missing (9999)"});
  expect_error(epw("negative.epw",
                   [](auto& l) {
                     l[8 + 12] = epw_row({1, 1, 13, 100, -5}, 1);
                   }),
               Kind::Invalid, {"negative.epw:21:", "diffuse horizontal irradiance -5 is negative"});
  expect_error(epw("hour25.epw",
                   [](auto& l) {
                     l[8 + 24] = epw_row({1, 2, 25, 0, 0}, 1);
                   }),
               Kind::Invalid, {"hour25.epw:33:", "hour 25 is not 1 to 24"});
  expect_error(epw("subhourly.epw", [](auto& l) { l[7] = "DATA PERIODS,1,4,Data,Wednesday, 1/ 1,12/31"; }), Kind::Invalid,
               {"subhourly.epw:8:", "4 records an hour: only hourly files are read"});
  expect_error(epw("latitude.epw", [](auto& l) { l[0] = "LOCATION,Nowhere,-,-,-,0,95,0,0,0"; }), Kind::Invalid,
               {"latitude.epw:1:", "latitude 95 is outside -90 to 90"});
  expect_error(epw("location.epw", [](auto& l) { l[0] = "LOCATION,Berlin,52.5"; }), Kind::Invalid,
               {"location.epw:1:", "the LOCATION record has 3 fields"});
  expect_error(epw("nolocation.epw", [](auto& l) { l[0] = "Berlin"; }), Kind::Unreadable,
               {"nolocation.epw:1:", "not an EPW file"});
  expect_error(epw("noperiods.epw", [](auto& l) { l.erase(l.begin() + 1, l.begin() + 8); }), Kind::Unreadable,
               {"noperiods.epw:1:", "no DATA PERIODS record"});
  auto wea = [](const std::string& name, const Change& change) { return changed(name, wea_lines(1), change); };
  expect_error(wea("values.wea", [](auto& l) { l[50] = "1 2 19.5 0"; }), Kind::Invalid,
               {"values.wea:51:", "4 values: a WEA row has 5"});
  expect_error(wea("header.wea", [](auto& l) { l[3] = "timezone -15"; }), Kind::Invalid,
               {"header.wea:4:", "'timezone' where the header's time_zone line is due"});
  expect_error(wea("units.wea", [](auto& l) { l[5] = "weather_data_file_units 4"; }), Kind::Invalid,
               {"units.wea:6:", "weather_data_file_units 4 is outside 1 to 3"});
  expect_error(wea("subhourly.wea", [](auto& l) { l.insert(l.begin() + 7, "1 1 0.75 0 0"); }), Kind::Invalid,
               {"subhourly.wea:8:", "a second row for hour 1 of 1 January: only hourly files are read"});
  expect_error(wea("notwea.wea", [](auto& l) { l[0] = "latitude 52"; }), Kind::Unreadable, {"notwea.wea:1:", "not a WEA file"});
  expect_error(write("binary.epw", {std::string("LOCATION\0,x", 11)}), Kind::Unreadable, {"binary.epw:1:", "NUL byte"});
  expect_error(write("weather.csv", {"x"}), Kind::Unreadable, {"weather.csv", "an EnergyPlus .epw or a Radiance .wea"});
}

// The year's skies: each hour's sun at its time (the middle of the hour), the Perez sky of
// its irradiances as a point-in-time [sky] makes it, dark hours where the sky is 0, and
// a sun below the horizon with direct light counted (its light left out).
TEST(Weather, TheYearsSkiesTakeEachHoursSunAndLight) {
  const sc::Weather w = sc::read_weather(write("skies.epw", epw_lines()));
  std::size_t below = 0;
  const std::vector<sc::HourSky> skies = sc::year_skies(w, &below);
  ASSERT_EQ(skies.size(), sc::kHoursPerYear);
  const std::vector<Row> rows = year_rows();
  std::size_t dark = 0, expected_below = 0;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const sc::SunPosition sun = sc::sun_position(w.site, {2025, rows[k].month, rows[k].day, rows[k].hour - 0.5});
    ASSERT_NEAR(skies[k].altitude_deg, sun.altitude_deg, 1e-9) << k;
    dark += skies[k].dark;
    ASSERT_EQ(skies[k].dark, rows[k].dh == 0) << k;
    if (rows[k].dh > 0 && rows[k].dn > 0 && sun.altitude_deg <= 0) ++expected_below;
  }
  EXPECT_EQ(dark, 365u * 13);
  EXPECT_EQ(below, expected_below);
  EXPECT_GT(below, 100u);  // Berlin's winter: 08:00-09:00 and 16:00-18:00 are before sunrise or after sunset
  // 21 March 12:30: the Perez sky of its irradiances (130 and 100 + 1908 mod 7 W/m^2).
  const sc::HourSky& h = skies[1908];
  sc::PerezInput in;
  in.illuminance = false;
  in.direct_normal = 130;
  in.diffuse_horizontal = 100 + 1908 % 7;
  in.sun_zenith_deg = 90 - h.altitude_deg;
  in.day_of_year = 80;
  const sc::PerezSky p = sc::perez_sky(in);
  for (std::size_t c = 0; c < 5; ++c) EXPECT_DOUBLE_EQ(h.perez[c], p.coefficients[c]);
  EXPECT_DOUBLE_EQ(h.diffuse_horizontal_illuminance, p.diffuse_horizontal_illuminance);
  EXPECT_DOUBLE_EQ(h.direct_normal_illuminance, p.direct_normal_illuminance);
}

// Reinhart's patches: the counts, each patch's own centre inside it, the solid angles and
// cosine integrals summing to the hemisphere's, and the numbering of Radiance's
// reinhartb.cal (its formula restated below, independently of SkyPatches).
TEST(SkyPatches, AreReinhartsSubdivision) {
  for (const int mf : {1, 2, 4, 6}) {
    const sc::SkyPatches p(mf);
    EXPECT_EQ(p.size(), static_cast<std::size_t>(144 * mf * mf + 1)) << mf;
    double omega = 0, cosine = 0;
    for (int k = 0; k < static_cast<int>(p.size()); ++k) {
      omega += p.solid_angle(k);
      cosine += p.cosine_integral(k);
      double alt = 0, az = 0;
      p.centre(k, alt, az);
      ASSERT_EQ(p.patch_of(alt, az), k) << mf << " " << k;
    }
    EXPECT_NEAR(omega, 2 * std::numbers::pi, 1e-12);
    EXPECT_NEAR(cosine, std::numbers::pi, 1e-12);
    // reinhartb.cal: alpha = 90 / (7 MF + 0.5); row floor(alt / alpha); rnaz(r) = 1 for
    // the cap (r > 7 MF - 0.5), else MF tnaz(floor((r + 0.5) / MF) + 1); the azimuth's bin
    // floor((az + inc / 2) / inc), 0 past 359.9999 - inc / 2; rows accumulate.
    const double alpha = 90.0 / (7 * mf + 0.5);
    const int tnaz[7] = {30, 30, 24, 24, 18, 12, 6};
    auto rnaz = [&](int r) { return r > 7 * mf - 0.5 ? 1 : mf * tnaz[static_cast<int>(std::floor((r + 0.5) / mf))]; };
    for (double alt = 0.05; alt < 90; alt += 0.731)
      for (double az = 0.013; az < 360; az += 1.377) {
        const int row = static_cast<int>(std::floor(alt / alpha));
        int first = 0;
        for (int r = 0; r < row; ++r) first += rnaz(r);
        const double inc = 360.0 / rnaz(row);
        const int bin = 359.9999 - 0.5 * inc - az > 0 ? static_cast<int>(std::floor((az + 0.5 * inc) / inc)) : 0;
        ASSERT_EQ(p.patch_of(alt, az), first + bin) << mf << " " << alt << " " << az;
      }
  }
  const sc::SkyPatches t(1);
  EXPECT_EQ(t.patch_of(1, 0), 0);      // the first patch is centred on north
  EXPECT_EQ(t.patch_of(1, 354.1), 0);  // and spans 354 to 6 degrees
  EXPECT_EQ(t.patch_of(1, 6.1), 1);    // east of it comes next
  EXPECT_EQ(t.patch_of(89.9, 123), 144);
  EXPECT_EQ(t.patch_of(-0.1, 0), -1);
  EXPECT_THROW(sc::SkyPatches(0), std::invalid_argument);
}

// A sky in patches stands for its sky: the patches' mean luminances (over their solid
// angle) times their cosine integrals sum to the sky's diffuse horizontal illuminance
// within the patches' discretisation, and the ground's is rho (E_dh + E_dn sin altitude) /
// pi. The mean over a patch is not weighted by a horizontal plane's cosine (a window's
// plane weights it otherwise), so the sum is high by the cosine's covariance with the
// luminance within the patches: measured +0.13% to +0.82% at MF 1 (the low sun's
// circumsolar peak the most) and +0.008% to +0.056% at MF 4; tested to 1% and 0.1%.
TEST(SkyPatches, APatchSkySumsToItsSky) {
  sc::Site site;
  site.latitude = 52.52;
  site.longitude = 13.405;
  site.time_zone = 1;
  struct Case {
    double altitude, dn, dh;
  };
  for (const Case& c : {Case{37.7, 600, 120}, Case{15, 50, 200}, Case{60, 850, 90}, Case{5, 300, 40}}) {
    sc::PerezInput in;
    in.illuminance = false;
    in.direct_normal = c.dn;
    in.diffuse_horizontal = c.dh;
    in.sun_zenith_deg = 90 - c.altitude;
    in.day_of_year = 172;
    const sc::PerezSky p = sc::perez_sky(in);
    sc::HourSky h;
    h.dark = false;
    h.altitude_deg = c.altitude;
    h.azimuth_deg = 200;
    h.perez = p.coefficients;
    h.diffuse_horizontal_illuminance = p.diffuse_horizontal_illuminance;
    h.direct_normal_illuminance = p.direct_normal_illuminance;
    for (const auto& [mf, tolerance] : {std::pair{1, 1e-2}, std::pair{4, 1e-3}}) {
      const sc::SkyPatches patches(mf);
      const std::vector<double> l = sc::patch_luminances(h, site, 0.2, patches);
      ASSERT_EQ(l.size(), patches.size() + 1);
      double e = 0;
      for (std::size_t k = 0; k < patches.size(); ++k) e += l[k + 1] * patches.cosine_integral(static_cast<int>(k));
      EXPECT_NEAR(e / h.diffuse_horizontal_illuminance, 1, tolerance) << c.altitude << " MF " << mf;
      const double ground =
          0.2 * (h.diffuse_horizontal_illuminance + h.direct_normal_illuminance * std::sin(c.altitude * std::numbers::pi / 180)) /
          std::numbers::pi;
      EXPECT_NEAR(l[0], ground, 1e-9 * ground);
      // The year's normalisation, on 64 x 128 cells (patch_luminances'), against the full
      // 512 x 1024: measured within 9.5e-5 (the patches' own error is 1e-3 and more).
      EXPECT_NEAR(sc::sky_shape_integral(sc::hour_sky_light(h, site, 0.2), 64, 128) /
                      sc::sky_shape_integral(sc::hour_sky_light(h, site, 0.2)),
                  1, 2e-4);
    }
  }
}

// The suns' grid follows the sun's path: every hour of a year with the sun above the
// columns' lowest altitude lies in a cell whose corners are above the horizon, its weights
// are a partition of 1, and they put the sun where it is: the weighted mean of the
// corners' directions is the hour's own to the grid's second order. Measured at 13 x 25:
// within 0.12 degrees at Berlin, 0.07 at Sydney, 0.04 at Singapore (tested to 0.25). Beyond
// the polar circles the hour angle of sunrise changes as a square root of the declination
// near the polar days and nights, and the cells beside them bend: at Tromso 847 of 4345
// hours off by more than 0.25 degrees, the worst by 4.7 (in May and July, the sun low in
// the north-east and north-west; 2.3 degrees at 49 rows). A node's own position is made of
// it alone (or of nodes at the same place: a polar night's first row is one point).
TEST(SunPathGrid, MakesEveryHoursSunOfItsCell) {
  constexpr double kDeg = std::numbers::pi / 180;
  for (const double latitude : {52.52, -33.87, 1.35, 69.65}) {
    sc::Site site;
    site.latitude = latitude;
    site.longitude = 13.4;
    site.time_zone = 1;
    const sc::SunPathGrid grid(13, 25, latitude);
    double worst = 0;
    std::size_t hours = 0, off = 0;
    for (int month = 1; month <= 12; ++month)
      for (int day = 1; day <= kDays[month - 1]; ++day)
        for (int hour = 0; hour < 24; ++hour) {
          const sc::SunPosition p = sc::sun_position(site, {2025, month, day, hour + 0.5});
          if (p.altitude_deg < sc::SunPathGrid::kLowestAltitude + 0.1) continue;  // refraction lifts the lowest suns
          ++hours;
          const sc::Vec3 w = sc::sky_direction(site, p.altitude_deg, p.azimuth_deg);
          sc::Vec3 mean{};
          double sum = 0;
          std::vector<sc::Vec3> corners;
          for (const auto& [node, weight] : grid.weights(p.altitude_deg, p.azimuth_deg)) {
            ASSERT_GE(weight, 0);
            sum += weight;
            if (!(weight > 0)) continue;
            double alt = 0, az = 0;
            ASSERT_TRUE(grid.node(static_cast<int>(node) / grid.columns(), static_cast<int>(node) % grid.columns(), alt, az))
                << latitude << " " << month << "-" << day << " " << hour;
            corners.push_back(sc::sky_direction(site, alt, az));
            mean = mean + weight * corners.back();
          }
          // The sun is no farther from a corner than the cell is wide.
          const auto angle = [](const sc::Vec3& a, const sc::Vec3& b) { return std::acos(std::min(1.0, sc::dot(a, b))); };
          double wide = 0;
          for (const sc::Vec3& a : corners)
            for (const sc::Vec3& b : corners) wide = std::max(wide, angle(a, b));
          for (const sc::Vec3& a : corners) EXPECT_LE(angle(a, w), wide + 1e-9) << latitude << " " << month << "-" << day;
          EXPECT_NEAR(sum, 1, 1e-12);
          const double miss = std::acos(std::min(1.0, sc::dot(mean, w) / std::sqrt(sc::dot(mean, mean))));
          off += miss > 0.25 * kDeg ? 1u : 0u;
          worst = std::max(worst, miss);
        }
    EXPECT_GT(hours, 2000u) << latitude;
    if (std::abs(latitude) < 66) {
      EXPECT_LT(worst, 0.25 * kDeg) << latitude;
      EXPECT_EQ(off, 0u) << latitude;
    } else {  // measured: 4.66 degrees, 847 of 4345 hours
      EXPECT_LT(worst, 5 * kDeg) << latitude;
      EXPECT_LT(off, hours / 5) << latitude;
    }
    for (int r = 0; r < grid.rows(); ++r)
      for (int c = 0; c < grid.columns(); ++c) {
        double alt = 0, az = 0;
        if (!grid.node(r, c, alt, az)) continue;
        sc::Vec3 mean{};
        for (const auto& [node, weight] : grid.weights(alt, az)) {
          double a = 0, z = 0;
          if (weight > 0 && grid.node(static_cast<int>(node) / grid.columns(), static_cast<int>(node) % grid.columns(), a, z))
            mean = mean + weight * sc::sky_direction(site, a, z);
        }
        const sc::Vec3 v = sc::sky_direction(site, alt, az);
        // 1e-8: within 1.4e-4 radians (the inverse's rounding, amplified by the square root
        // beside a polar row: 2.2e-9 measured there, 1e-15 elsewhere).
        EXPECT_NEAR(sc::dot(mean, v), 1, std::abs(latitude) < 66 ? 1e-12 : 1e-8) << latitude << " " << r << " " << c;
      }
  }
  EXPECT_THROW(sc::SunPathGrid(1, 25, 50), std::invalid_argument);
  EXPECT_THROW(sc::SunPathGrid(13, 25, 90), std::invalid_argument);
}
