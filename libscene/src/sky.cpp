#include "qmcrad/scene/sky.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace qmcrad::scene {

namespace {

using std::numbers::pi;

// ISO 15469's table 1 (with its six gradation and six indicatrix groups).
constexpr CieSkyType kTypes[] = {
    {1, 4.0, -0.70, 0, -1.0, 0.00, "overcast, steep gradation towards the zenith, azimuthal uniformity"},
    {2, 4.0, -0.70, 2, -1.5, 0.15, "overcast, steep gradation, slight brightening towards the sun"},
    {3, 1.1, -0.80, 0, -1.0, 0.00, "overcast, moderately graded, azimuthal uniformity"},
    {4, 1.1, -0.80, 2, -1.5, 0.15, "overcast, moderately graded, slight brightening towards the sun"},
    {5, 0.0, -1.00, 0, -1.0, 0.00, "sky of uniform luminance"},
    {6, 0.0, -1.00, 2, -1.5, 0.15, "partly cloudy, no gradation towards the zenith, slight brightening towards the sun"},
    {7, 0.0, -1.00, 5, -2.5, 0.30, "partly cloudy, no gradation towards the zenith, brighter circumsolar region"},
    {8, 0.0, -1.00, 10, -3.0, 0.45, "partly cloudy, no gradation towards the zenith, distinct solar corona"},
    {9, -1.0, -0.55, 2, -1.5, 0.15, "partly cloudy, the sun obscured"},
    {10, -1.0, -0.55, 5, -2.5, 0.30, "partly cloudy, brighter circumsolar region"},
    {11, -1.0, -0.55, 10, -3.0, 0.45, "white-blue sky with a distinct solar corona"},
    {12, -1.0, -0.32, 10, -3.0, 0.45, "CIE standard clear sky, low illuminance turbidity"},
    {13, -1.0, -0.32, 16, -3.0, 0.30, "CIE standard clear sky, polluted atmosphere"},
    {14, -1.0, -0.15, 16, -3.0, 0.30, "cloudless turbid sky with a broad solar corona"},
    {15, -1.0, -0.15, 24, -2.8, 0.15, "white-blue turbid sky with a broad solar corona"},
};

// The largest of cos^2 over [chi0, chi1] within [0, pi].
double max_cos2(double chi0, double chi1) {
  if (chi0 <= 0 || chi1 >= pi) return 1;
  const double a = std::cos(chi0), b = std::cos(chi1);
  return std::max(a * a, b * b);  // cos^2 falls on [0, pi/2] and rises on [pi/2, pi]
}

}  // namespace

std::span<const CieSkyType> cie_sky_types() { return kTypes; }

const CieSkyType& cie_sky_type(int t) {
  if (t < 1 || t > 15) throw std::invalid_argument("CIE sky type " + std::to_string(t) + " is not one of 1 to 15");
  return kTypes[t - 1];
}

double cie_gradation(const CieSkyType& t, double s) { return s > 0 ? 1 + t.a * std::exp(t.b / s) : 1.0; }

double cie_indicatrix(const CieSkyType& t, double chi) {
  const double c = std::cos(chi);
  return 1 + t.c * (std::exp(t.d * chi) - std::exp(t.d * pi / 2)) + t.e * c * c;
}

double cie_shape(const Light& sky, const Vec3& w) {
  const CieSkyType& t = kTypes[std::clamp(sky.cie_type, 1, 15) - 1];
  const double s = std::clamp(dot(w, sky.direction), 0.0, 1.0);
  const double chi = std::acos(std::clamp(dot(w, sky.sun), -1.0, 1.0));
  return cie_gradation(t, s) * cie_indicatrix(t, chi);
}

double cie_shape_integral(const Light& sky) {
  // Cells of equal solid angle: s = cos Z in 512 rows, the azimuth in 1024 columns, about
  // the zenith in any frame (the integral does not depend on it).
  constexpr int kRows = 512, kCols = 1024;
  const Vec3 z = sky.direction;
  const Vec3 t0 = std::abs(z.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  const Vec3 u = (1 / length(t0 - dot(t0, z) * z)) * (t0 - dot(t0, z) * z), v = cross(z, u);
  const CieSkyType& type = kTypes[std::clamp(sky.cie_type, 1, 15) - 1];
  double sum = 0;
  for (int i = 0; i < kRows; ++i) {
    const double s = (i + 0.5) / kRows, r = std::sqrt(std::max(0.0, 1 - s * s));
    const double grad = cie_gradation(type, s);
    double row = 0;
    for (int j = 0; j < kCols; ++j) {
      const double ph = 2 * pi * (j + 0.5) / kCols;
      const Vec3 w = (r * std::cos(ph)) * u + (r * std::sin(ph)) * v + s * z;
      row += cie_indicatrix(type, std::acos(std::clamp(dot(w, sky.sun), -1.0, 1.0)));
    }
    sum += grad * s * row;
  }
  return sum * (2 * pi / (static_cast<double>(kRows) * kCols));
}

double cie_shape_bound(const CieSkyType& t, double s0, double s1, double chi0, double chi1) {
  // phi is monotone in s (a exp(b / s), b < 0, rises with s; a's sign says which way), and
  // so is the indicatrix's exponential in chi (d < 0, c >= 0: it falls); both are positive.
  const double grad = std::max(cie_gradation(t, std::max(s0, 0.0)), cie_gradation(t, std::min(s1, 1.0)));
  chi0 = std::max(chi0, 0.0);
  chi1 = std::min(chi1, pi);
  const double ind = 1 + t.c * (std::exp(t.d * chi0) - std::exp(t.d * pi / 2)) + t.e * max_cos2(chi0, chi1);
  return grad * ind;
}

}  // namespace qmcrad::scene
