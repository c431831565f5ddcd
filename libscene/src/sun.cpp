// The sun's position, and the daylight factor's reference (daylight.hpp). The position is
// the solar position algorithm of I. Reda and A. Andreas, "Solar position algorithm for
// solar radiation applications", Solar Energy 76 (2004) 577-589, with its 2007
// corrigendum: the Earth's heliocentric position from the VSOP87 periodic terms below (the
// report's tables A4.2 and A4.3), the nutation of IAU 1980, the aberration, the apparent
// sidereal time, the topocentric parallax, and no refraction. The terms are data; the
// arithmetic is written for this file.

#include <algorithm>
#include <cmath>
#include <numbers>
#include <span>
#include <stdexcept>
#include <string>

#include "qmcrad/scene/daylight.hpp"
#include "qmcrad/scene/photometry.hpp"
#include "qmcrad/scene/scene.hpp"

namespace qmcrad::scene {

namespace {

struct Term {
  double a, b, c;  // a cos(b + c tau), tau in Julian millennia of TT from J2000
};
struct Nutation {
  int multiple[5];
  double a, b, c, d;
};

// Earth's heliocentric longitude L, latitude B (1e-8 rad) and radius R (1e-8 au): each the
// series sum_i tau^i sum_terms a cos(b + c tau).
constexpr Term kL0[] = {
    {175347046, 0, 0},           {3341656, 4.6692568, 6283.07585},
    {34894, 4.6261, 12566.1517}, {3497, 2.7441, 5753.3849},
    {3418, 2.8289, 3.5231},      {3136, 3.6277, 77713.7715},
    {2676, 4.4181, 7860.4194},   {2343, 6.1352, 3930.2097},
    {1324, 0.7425, 11506.7698},  {1273, 2.0371, 529.691},
    {1199, 1.1096, 1577.3435},   {990, 5.233, 5884.927},
    {902, 2.045, 26.298},        {857, 3.508, 398.149},
    {780, 1.179, 5223.694},      {753, 2.533, 5507.553},
    {505, 4.583, 18849.228},     {492, 4.205, 775.523},
    {357, 2.92, 0.067},          {317, 5.849, 11790.629},
    {284, 1.899, 796.298},       {271, 0.315, 10977.079},
    {243, 0.345, 5486.778},      {206, 4.806, 2544.314},
    {205, 1.869, 5573.143},      {202, 2.458, 6069.777},
    {156, 0.833, 213.299},       {132, 3.411, 2942.463},
    {126, 1.083, 20.775},        {115, 0.645, 0.98},
    {103, 0.636, 4694.003},      {102, 0.976, 15720.839},
    {102, 4.267, 7.114},         {99, 6.21, 2146.17},
    {98, 0.68, 155.42},          {86, 5.98, 161000.69},
    {85, 1.3, 6275.96},          {85, 3.67, 71430.7},
    {80, 1.81, 17260.15},        {79, 3.04, 12036.46},
    {75, 1.76, 5088.63},         {74, 3.5, 3154.69},
    {74, 4.68, 801.82},          {70, 0.83, 9437.76},
    {62, 3.98, 8827.39},         {61, 1.82, 7084.9},
    {57, 2.78, 6286.6},          {56, 4.39, 14143.5},
    {56, 3.47, 6279.55},         {52, 0.19, 12139.55},
    {52, 1.33, 1748.02},         {51, 0.28, 5856.48},
    {49, 0.49, 1194.45},         {41, 5.37, 8429.24},
    {41, 2.4, 19651.05},         {39, 6.17, 10447.39},
    {37, 6.04, 10213.29},        {37, 2.57, 1059.38},
    {36, 1.71, 2352.87},         {36, 1.78, 6812.77},
    {33, 0.59, 17789.85},        {30, 0.44, 83996.85},
    {30, 2.74, 1349.87},         {25, 3.16, 4690.48},
};
constexpr Term kL1[] = {
    {628331966747, 0, 0},       {206059, 2.678235, 6283.07585},
    {4303, 2.6351, 12566.1517}, {425, 1.59, 3.523},
    {119, 5.796, 26.298},       {109, 2.966, 1577.344},
    {93, 2.59, 18849.23},       {72, 1.14, 529.69},
    {68, 1.87, 398.15},         {67, 4.41, 5507.55},
    {59, 2.89, 5223.69},        {56, 2.17, 155.42},
    {45, 0.4, 796.3},           {36, 0.47, 775.52},
    {29, 2.65, 7.11},           {21, 5.34, 0.98},
    {19, 1.85, 5486.78},        {19, 4.97, 213.3},
    {17, 2.99, 6275.96},        {16, 0.03, 2544.31},
    {16, 1.43, 2146.17},        {15, 1.21, 10977.08},
    {12, 2.83, 1748.02},        {12, 3.26, 5088.63},
    {12, 5.27, 1194.45},        {12, 2.08, 4694},
    {11, 0.77, 553.57},         {10, 1.3, 6286.6},
    {10, 4.24, 1349.87},        {9, 2.7, 242.73},
    {9, 5.64, 951.72},          {8, 5.3, 2352.87},
    {6, 2.65, 9437.76},         {6, 4.67, 4690.48},
};
constexpr Term kL2[] = {
    {52919, 0, 0},      {8720, 1.0721, 6283.0758}, {309, 0.867, 12566.152}, {27, 0.05, 3.52},   {16, 5.19, 26.3},
    {16, 3.68, 155.42}, {10, 0.76, 18849.23},      {9, 2.06, 77713.77},     {7, 0.83, 775.52},  {5, 4.66, 1577.34},
    {4, 1.03, 7.11},    {4, 3.44, 5573.14},        {3, 5.14, 796.3},        {3, 6.05, 5507.55}, {3, 1.19, 242.73},
    {3, 6.12, 529.69},  {3, 0.31, 398.15},         {3, 2.28, 553.57},       {2, 4.38, 5223.69}, {2, 3.75, 0.98},
};
constexpr Term kL3[] = {
    {289, 5.844, 6283.076}, {35, 0, 0},         {17, 5.49, 12566.15}, {3, 5.2, 155.42},
    {1, 4.72, 3.52},        {1, 5.3, 18849.23}, {1, 5.97, 242.73},
};
constexpr Term kL4[] = {
    {114, 3.142, 0},
    {8, 4.13, 6283.08},
    {1, 3.84, 12566.15},
};
constexpr Term kL5[] = {
    {1, 3.14, 0},
};
constexpr std::span<const Term> kL[] = {kL0, kL1, kL2, kL3, kL4, kL5};
constexpr Term kB0[] = {
    {280, 3.199, 84334.662}, {102, 5.422, 5507.553}, {80, 3.88, 5223.69}, {44, 3.7, 2352.87}, {32, 4, 1577.34},
};
constexpr Term kB1[] = {
    {9, 3.9, 5507.55},
    {6, 1.73, 5223.69},
};
constexpr std::span<const Term> kB[] = {kB0, kB1};
constexpr Term kR0[] = {
    {100013989, 0, 0},
    {1670700, 3.0984635, 6283.07585},
    {13956, 3.05525, 12566.1517},
    {3084, 5.1985, 77713.7715},
    {1628, 1.1739, 5753.3849},
    {1576, 2.8469, 7860.4194},
    {925, 5.453, 11506.77},
    {542, 4.564, 3930.21},
    {472, 3.661, 5884.927},
    {346, 0.964, 5507.553},
    {329, 5.9, 5223.694},
    {307, 0.299, 5573.143},
    {243, 4.273, 11790.629},
    {212, 5.847, 1577.344},
    {186, 5.022, 10977.079},
    {175, 3.012, 18849.228},
    {110, 5.055, 5486.778},
    {98, 0.89, 6069.78},
    {86, 5.69, 15720.84},
    {86, 1.27, 161000.69},
    {65, 0.27, 17260.15},
    {63, 0.92, 529.69},
    {57, 2.01, 83996.85},
    {56, 5.24, 71430.7},
    {49, 3.25, 2544.31},
    {47, 2.58, 775.52},
    {45, 5.54, 9437.76},
    {43, 6.01, 6275.96},
    {39, 5.36, 4694},
    {38, 2.39, 8827.39},
    {37, 0.83, 19651.05},
    {37, 4.9, 12139.55},
    {36, 1.67, 12036.46},
    {35, 1.84, 2942.46},
    {33, 0.24, 7084.9},
    {32, 0.18, 5088.63},
    {32, 1.78, 398.15},
    {28, 1.21, 6286.6},
    {28, 1.9, 6279.55},
    {26, 4.59, 10447.39},
};
constexpr Term kR1[] = {
    {103019, 1.10749, 6283.07585}, {1721, 1.0644, 12566.1517}, {702, 3.142, 0},      {32, 1.02, 18849.23}, {31, 2.84, 5507.55},
    {25, 1.32, 5223.69},           {18, 1.42, 1577.34},        {10, 5.91, 10977.08}, {9, 1.42, 6275.96},   {9, 0.27, 5486.78},
};
constexpr Term kR2[] = {
    {4359, 5.7846, 6283.0758}, {124, 5.579, 12566.152}, {12, 3.14, 0},
    {9, 3.63, 77713.77},       {6, 1.87, 5573.14},      {3, 5.47, 18849.23},
};
constexpr Term kR3[] = {
    {145, 4.273, 6283.076},
    {7, 3.92, 12566.15},
};
constexpr Term kR4[] = {
    {4, 2.56, 6283.08},
};
constexpr std::span<const Term> kR[] = {kR0, kR1, kR2, kR3, kR4};

// Nutation: the multiples of X0..X4 in the argument, then a + b T (psi) and c + d T (epsilon), 0.0001".
constexpr Nutation kNutation[] = {
    {{0, 0, 0, 0, 1}, -171996, -174.2, 92025, 8.9},
    {{-2, 0, 0, 2, 2}, -13187, -1.6, 5736, -3.1},
    {{0, 0, 0, 2, 2}, -2274, -0.2, 977, -0.5},
    {{0, 0, 0, 0, 2}, 2062, 0.2, -895, 0.5},
    {{0, 1, 0, 0, 0}, 1426, -3.4, 54, -0.1},
    {{0, 0, 1, 0, 0}, 712, 0.1, -7, 0},
    {{-2, 1, 0, 2, 2}, -517, 1.2, 224, -0.6},
    {{0, 0, 0, 2, 1}, -386, -0.4, 200, 0},
    {{0, 0, 1, 2, 2}, -301, 0, 129, -0.1},
    {{-2, -1, 0, 2, 2}, 217, -0.5, -95, 0.3},
    {{-2, 0, 1, 0, 0}, -158, 0, 0, 0},
    {{-2, 0, 0, 2, 1}, 129, 0.1, -70, 0},
    {{0, 0, -1, 2, 2}, 123, 0, -53, 0},
    {{2, 0, 0, 0, 0}, 63, 0, 0, 0},
    {{0, 0, 1, 0, 1}, 63, 0.1, -33, 0},
    {{2, 0, -1, 2, 2}, -59, 0, 26, 0},
    {{0, 0, -1, 0, 1}, -58, -0.1, 32, 0},
    {{0, 0, 1, 2, 1}, -51, 0, 27, 0},
    {{-2, 0, 2, 0, 0}, 48, 0, 0, 0},
    {{0, 0, -2, 2, 1}, 46, 0, -24, 0},
    {{2, 0, 0, 2, 2}, -38, 0, 16, 0},
    {{0, 0, 2, 2, 2}, -31, 0, 13, 0},
    {{0, 0, 2, 0, 0}, 29, 0, 0, 0},
    {{-2, 0, 1, 2, 2}, 29, 0, -12, 0},
    {{0, 0, 0, 2, 0}, 26, 0, 0, 0},
    {{-2, 0, 0, 2, 0}, -22, 0, 0, 0},
    {{0, 0, -1, 2, 1}, 21, 0, -10, 0},
    {{0, 2, 0, 0, 0}, 17, -0.1, 0, 0},
    {{2, 0, -1, 0, 1}, 16, 0, -8, 0},
    {{-2, 2, 0, 2, 2}, -16, 0.1, 7, 0},
    {{0, 1, 0, 0, 1}, -15, 0, 9, 0},
    {{-2, 0, 1, 0, 1}, -13, 0, 7, 0},
    {{0, -1, 0, 0, 1}, -12, 0, 6, 0},
    {{0, 0, 2, -2, 0}, 11, 0, 0, 0},
    {{2, 0, -1, 2, 1}, -10, 0, 5, 0},
    {{2, 0, 1, 2, 2}, -8, 0, 3, 0},
    {{0, 1, 0, 2, 2}, 7, 0, -3, 0},
    {{-2, 1, 1, 0, 0}, -7, 0, 0, 0},
    {{0, -1, 0, 2, 2}, -7, 0, 3, 0},
    {{2, 0, 0, 2, 1}, -7, 0, 3, 0},
    {{2, 0, 1, 0, 0}, 6, 0, 0, 0},
    {{-2, 0, 2, 2, 2}, 6, 0, -3, 0},
    {{-2, 0, 1, 2, 1}, 6, 0, -3, 0},
    {{2, 0, -2, 0, 1}, -6, 0, 3, 0},
    {{2, 0, 0, 0, 1}, -6, 0, 3, 0},
    {{0, -1, 1, 0, 0}, 5, 0, 0, 0},
    {{-2, -1, 0, 2, 1}, -5, 0, 3, 0},
    {{-2, 0, 0, 0, 1}, -5, 0, 3, 0},
    {{0, 0, 2, 2, 1}, -5, 0, 3, 0},
    {{-2, 0, 2, 0, 1}, 4, 0, 0, 0},
    {{-2, 1, 0, 2, 1}, 4, 0, 0, 0},
    {{0, 0, 1, -2, 0}, 4, 0, 0, 0},
    {{-1, 0, 1, 0, 0}, -4, 0, 0, 0},
    {{-2, 1, 0, 0, 0}, -4, 0, 0, 0},
    {{1, 0, 0, 0, 0}, -4, 0, 0, 0},
    {{0, 0, 1, 2, 0}, 3, 0, 0, 0},
    {{0, 0, -2, 2, 2}, -3, 0, 0, 0},
    {{-1, -1, 1, 0, 0}, -3, 0, 0, 0},
    {{0, 1, 1, 0, 0}, -3, 0, 0, 0},
    {{0, -1, 1, 2, 2}, -3, 0, 0, 0},
    {{2, -1, -1, 2, 2}, -3, 0, 0, 0},
    {{0, 0, 3, 2, 2}, -3, 0, 0, 0},
    {{2, -1, 0, 2, 2}, -3, 0, 0, 0},
};

constexpr double kDeg = std::numbers::pi / 180;

double wrap360(double deg) {
  const double w = std::fmod(deg, 360.0);
  return w < 0 ? w + 360 : w;
}

double series(std::span<const std::span<const Term>> powers, double tau) {
  double sum = 0, p = 1;
  for (const std::span<const Term> terms : powers) {
    double s = 0;
    for (const Term& t : terms) s += t.a * std::cos(t.b + t.c * tau);
    sum += s * p;
    p *= tau;
  }
  return sum / 1e8;
}

// The Julian day (UT) of a local standard time: Meeus's rule for the Gregorian calendar.
double julian_day(const LocalTime& t, double time_zone) {
  int y = t.year, m = t.month;
  if (m < 3) {
    y -= 1;
    m += 12;
  }
  const double a = std::floor(y / 100.0);
  const double day = t.day + (t.hours - time_zone) / 24;
  return std::floor(365.25 * (y + 4716)) + std::floor(30.6001 * (m + 1)) + day + (2 - a + std::floor(a / 4)) - 1524.5;
}

std::invalid_argument out_of_range(const std::string& what, double v) {
  return std::invalid_argument(what + " " + std::to_string(v) + " is out of range");
}

}  // namespace

bool valid_date(int year, int month, int day) {
  if (month < 1 || month > 12 || day < 1) return false;
  static constexpr int kDays[] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  const bool leap = (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
  return day <= kDays[month - 1] + (month == 2 && leap ? 1 : 0);
}

// F. Espenak and J. Meeus, "Five millennium canon of solar eclipses" (NASA TP-2006-214141),
// their polynomials from 1900 on, and the long-term parabola before and after. TT - UT
// moves the sun along the ecliptic only (the Earth's rotation takes UT), by 1.2e-5 degrees
// a second, so that even a minute's error moves it by less than 0.001 degrees.
double delta_topestimate(double y) {
  const double u = (y - 1820) / 100, parabola = -20 + 32 * u * u;
  if (y < 1900 || y >= 2150) return parabola;
  if (y < 1920) {
    const double t = y - 1900;
    return -2.79 + t * (1.494119 + t * (-0.0598939 + t * (0.0061966 - t * 0.000197)));
  }
  if (y < 1941) {
    const double t = y - 1920;
    return 21.20 + t * (0.84493 + t * (-0.076100 + t * 0.0020936));
  }
  if (y < 1961) {
    const double t = y - 1950;
    return 29.07 + t * (0.407 + t * (-1 / 233.0 + t / 2547.0));
  }
  if (y < 1986) {
    const double t = y - 1975;
    return 45.45 + t * (1.067 + t * (-1 / 260.0 - t / 718.0));
  }
  if (y < 2005) {
    const double t = y - 2000;
    return 63.86 + t * (0.3345 + t * (-0.060374 + t * (0.0017275 + t * (0.000651814 + t * 0.00002373599))));
  }
  if (y < 2050) {
    const double t = y - 2000;
    return 62.92 + t * (0.32217 + t * 0.005589);
  }
  return parabola - 0.5628 * (2150 - y);
}

SunPosition sun_position(const Site& site, const LocalTime& time, double delta_t) {
  if (!(std::abs(site.latitude) <= 90)) throw out_of_range("latitude", site.latitude);
  if (!(std::abs(site.longitude) <= 180)) throw out_of_range("longitude", site.longitude);
  if (!(std::abs(site.time_zone) <= 18)) throw out_of_range("time zone", site.time_zone);
  if (!(site.elevation > -6.5e6) || !std::isfinite(site.elevation)) throw out_of_range("elevation", site.elevation);
  if (time.year < -2000 || time.year > 6000 || !valid_date(time.year, time.month, time.day))
    throw std::invalid_argument("the date " + std::to_string(time.year) + "-" + std::to_string(time.month) + "-" +
                                std::to_string(time.day) + " is not a date of the Gregorian calendar from -2000 to 6000");
  if (!(time.hours >= 0 && time.hours <= 24)) throw out_of_range("the hour", time.hours);
  if (std::isnan(delta_t)) delta_t = delta_topestimate(time.year + (time.month - 0.5) / 12);

  const double jd = julian_day(time, site.time_zone);
  const double jc = (jd - 2451545) / 36525;
  const double jce = (jd + delta_t / 86400 - 2451545) / 36525, jme = jce / 10;

  // The geocentric ecliptic position: the Earth's heliocentric one turned about.
  const double L = wrap360(series(kL, jme) / kDeg), B = series(kB, jme) / kDeg, R = series(kR, jme);
  const double theta = wrap360(L + 180), beta = -B;

  // Nutation in longitude and obliquity (degrees), from the five fundamental arguments.
  const double x[5] = {
      297.85036 + jce * (445267.111480 + jce * (-0.0019142 + jce / 189474)),  // mean elongation of the moon
      357.52772 + jce * (35999.050340 + jce * (-0.0001603 - jce / 300000)),   // mean anomaly of the sun
      134.96298 + jce * (477198.867398 + jce * (0.0086972 + jce / 56250)),    // mean anomaly of the moon
      93.27191 + jce * (483202.017538 + jce * (-0.0036825 + jce / 327270)),   // the moon's argument of latitude
      125.04452 + jce * (-1934.136261 + jce * (0.0020708 + jce / 450000)),    // its ascending node's longitude
  };
  double dpsi = 0, deps = 0;
  for (const Nutation& n : kNutation) {
    double arg = 0;
    for (int j = 0; j < 5; ++j) arg += n.multiple[j] * x[j];
    dpsi += (n.a + n.b * jce) * std::sin(arg * kDeg);
    deps += (n.c + n.d * jce) * std::cos(arg * kDeg);
  }
  dpsi /= 36000000;
  deps /= 36000000;

  // The true obliquity of the ecliptic (Laskar's polynomial, arcseconds, in U = tau / 10).
  const double U = jme / 10;
  const double eps0 =
      84381.448 +
      U * (-4680.93 +
           U * (-1.55 +
                U * (1999.25 + U * (-51.38 + U * (-249.67 + U * (-39.05 + U * (7.12 + U * (27.87 + U * (5.79 + U * 2.45)))))))));
  const double eps = (eps0 / 3600 + deps) * kDeg;

  // The apparent longitude (nutation and aberration), the apparent sidereal time at Greenwich.
  const double lambda = (theta + dpsi - 20.4898 / (3600 * R)) * kDeg;
  const double nu =
      wrap360(280.46061837 + 360.98564736629 * (jd - 2451545) + jc * jc * (0.000387933 - jc / 38710000)) + dpsi * std::cos(eps);
  const double b = beta * kDeg;
  const double alpha = std::atan2(std::sin(lambda) * std::cos(eps) - std::tan(b) * std::sin(eps), std::cos(lambda));
  const double delta = std::asin(std::sin(b) * std::cos(eps) + std::cos(b) * std::sin(eps) * std::sin(lambda));
  const double H = wrap360(nu + site.longitude - alpha / kDeg) * kDeg;

  // The topocentric position: the parallax of the observer on the reference ellipsoid.
  const double phi = site.latitude * kDeg, xi = 8.794 / (3600 * R) * kDeg;
  const double u = std::atan(0.99664719 * std::tan(phi));
  const double px = std::cos(u) + site.elevation / 6378140 * std::cos(phi);
  const double py = 0.99664719 * std::sin(u) + site.elevation / 6378140 * std::sin(phi);
  const double den = std::cos(delta) - px * std::sin(xi) * std::cos(H);
  const double dalpha = std::atan2(-px * std::sin(xi) * std::sin(H), den);
  const double delta_top = std::atan2((std::sin(delta) - py * std::sin(xi)) * std::cos(dalpha), den);
  const double Ht = H - dalpha;

  SunPosition p;
  p.altitude_deg =
      std::asin(std::clamp(std::sin(phi) * std::sin(delta_top) + std::cos(phi) * std::cos(delta_top) * std::cos(Ht), -1.0, 1.0)) /
      kDeg;
  // The azimuth from south, westward (the report's Gamma), then from north, eastward.
  const double gamma = std::atan2(std::sin(Ht), std::cos(Ht) * std::sin(phi) - std::tan(delta_top) * std::cos(phi)) / kDeg;
  p.azimuth_deg = wrap360(gamma + 180);
  p.distance_au = R;
  return p;
}

std::optional<double> daylight_factor_reference(const Scene& scene) {
  if (!scene.lights().empty() || scene.light_sources().size() != 1) return std::nullopt;
  const Light& sky = scene.light_sources()[0];
  if (sky.kind != Light::Kind::Sky) return std::nullopt;
  const double e_h = illuminance_lux(sky.irradiance);
  return e_h > 0 ? std::optional<double>(e_h) : std::nullopt;
}

Vec3 sky_direction(const Site& site, double altitude_deg, double azimuth_deg) {
  const Vec3 east = cross(site.north, site.up);
  const double ca = std::cos(altitude_deg * kDeg), sa = std::sin(altitude_deg * kDeg);
  const double cz = std::cos(azimuth_deg * kDeg), sz = std::sin(azimuth_deg * kDeg);
  const Vec3 w = (ca * cz) * site.north + (ca * sz) * east + sa * site.up;
  return (1 / length(w)) * w;
}

void altitude_azimuth(const Site& site, const Vec3& w, double& altitude_deg, double& azimuth_deg) {
  const Vec3 east = cross(site.north, site.up);
  const double s = dot(w, site.up), n = dot(w, site.north), e = dot(w, east);
  altitude_deg = std::atan2(s, std::hypot(n, e)) / kDeg;
  azimuth_deg = wrap360(std::atan2(e, n) / kDeg);
}

}  // namespace qmcrad::scene
