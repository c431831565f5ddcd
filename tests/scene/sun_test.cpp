// The sun's position (scene/daylight.hpp, src/sun.cpp).

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "qmcrad/scene/daylight.hpp"

namespace sc = qmcrad::scene;

namespace {

double angle_deg(sc::Vec3 a, sc::Vec3 b) {
  return std::atan2(sc::length(sc::cross(a, b)), sc::dot(a, b)) * 180 / std::numbers::pi;
}

}  // namespace

// Reda and Andreas's worked example (their report's table A5.1): Golden, Colorado, on
// 17 October 2003 at 12:30:30 local standard time (UTC - 7), elevation 1830.14 m, with TT -
// UT = 67 s: the topocentric elevation before refraction 39.872046 degrees, the azimuth
// 194.340241, the Earth 0.9965422974 au from the sun. The report prints six decimals.
TEST(Sun, ReproducesTheAlgorithmsWorkedExample) {
  sc::Site site;
  site.latitude = 39.742476;
  site.longitude = -105.1786;
  site.time_zone = -7;
  site.elevation = 1830.14;
  const sc::SunPosition p = sc::sun_position(site, {2003, 10, 17, 12.5 + 30 / 3600.0}, 67);
  EXPECT_NEAR(p.altitude_deg, 39.872046, 2e-6);
  EXPECT_NEAR(p.azimuth_deg, 194.340241, 2e-6);
  EXPECT_NEAR(p.distance_au, 0.9965422974, 1e-9);
}

// Against PyEphem (libastro: an independent implementation of the sun's theory; the table
// and the script that wrote it are fixtures/sun_reference.*): 12 sites in both hemispheres,
// the tropics (the sun within a degree of the zenith), beyond both polar circles (the
// midnight sun and the polar night), at 7 times of 5 years from 1950 to 2041, 372 in all.
// The algorithm's uncertainty is 0.0003 degrees, libastro's truncated series about 1
// arcsecond (0.0003), and the two estimates of TT - UT (at most a few seconds apart) move
// the sun along the ecliptic by 1.2e-5 degrees a second: 0.001 degrees covers them (the
// issue's floor was 0.01). Measured: at most 0.0002 degrees apart.
TEST(Sun, AgreesWithAnIndependentEphemerisEverywhere) {
  std::ifstream in(std::string(QMCRAD_FIXTURES) + "sun_reference.csv");
  ASSERT_TRUE(in) << "fixtures/sun_reference.csv";
  std::string line;
  std::getline(in, line);
  int rows = 0, below = 0;
  while (std::getline(in, line)) {
    for (char& c : line)
      if (c == ',') c = ' ';
    std::istringstream is(line);
    std::string name;
    sc::Site site;
    site.up = {0, 0, 1};
    site.north = {0, 1, 0};
    sc::LocalTime t;
    double alt = 0, az = 0;
    is >> name >> site.latitude >> site.longitude >> site.time_zone >> site.elevation >> t.year >> t.month >> t.day >> t.hours >>
        alt >> az;
    ASSERT_TRUE(is) << line;
    const sc::SunPosition p = sc::sun_position(site, t);
    EXPECT_LT(angle_deg(sc::sky_direction(site, p.altitude_deg, p.azimuth_deg), sc::sky_direction(site, alt, az)), 1e-3) << line;
    EXPECT_NEAR(p.altitude_deg, alt, 1e-3) << line;
    ++rows;
    below += alt < 0;
  }
  EXPECT_EQ(rows, 372);
  EXPECT_GT(below, 50);  // the night and the polar night are in it
}

// The scene's directions: azimuth clockwise from north seen from above (east = north x up).
TEST(Sun, DirectionsFollowTheSitesNorthAndUp) {
  sc::Site site;  // y up, north -z: east is +x
  const sc::Vec3 east = sc::sky_direction(site, 0, 90), south = sc::sky_direction(site, 0, 180);
  EXPECT_NEAR(east.x, 1, 1e-15);
  EXPECT_NEAR(south.z, 1, 1e-15);
  EXPECT_NEAR(sc::sky_direction(site, 90, 33).y, 1, 1e-15);
  double alt = 0, az = 0;
  sc::altitude_azimuth(site, sc::sky_direction(site, 25, 300), alt, az);
  EXPECT_NEAR(alt, 25, 1e-12);
  EXPECT_NEAR(az, 300, 1e-12);
}

TEST(Sun, RefusesWhatIsNoDateOrSite) {
  sc::Site site;
  EXPECT_THROW(sc::sun_position(site, {2023, 2, 29, 12}), std::invalid_argument);  // not a leap year
  EXPECT_NO_THROW(sc::sun_position(site, {2024, 2, 29, 12}));
  EXPECT_THROW(sc::sun_position(site, {2024, 13, 1, 12}), std::invalid_argument);
  EXPECT_THROW(sc::sun_position(site, {2024, 1, 1, 24.5}), std::invalid_argument);
  site.latitude = 91;
  EXPECT_THROW(sc::sun_position(site, {2024, 1, 1, 12}), std::invalid_argument);
  site.latitude = 0;
  site.longitude = std::nan("");
  EXPECT_THROW(sc::sun_position(site, {2024, 1, 1, 12}), std::invalid_argument);
}
