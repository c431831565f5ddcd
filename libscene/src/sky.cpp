#include "qmcrad/scene/sky.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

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
// The smallest, likewise.
double min_cos2(double chi0, double chi1) {
  chi0 = std::max(chi0, 0.0);
  chi1 = std::min(chi1, pi);
  if (chi0 <= pi / 2 && chi1 >= pi / 2) return 0;
  const double a = std::cos(chi0), b = std::cos(chi1);
  return std::min(a * a, b * b);
}

SkyShape shape_of(const CieSkyType& t) { return {t.a, t.b, t.c, t.d, t.e, std::exp(t.d * pi / 2), 0}; }

// Perez, Seals and Michalsky (1993), table 1: per clearness bin the coefficients x1 to x4
// of a, b, c, d and e (x = x1 + x2 Z + Delta (x3 + x4 Z); bin 1's c and d otherwise).
constexpr double kPerezLuminance[8][5][4] = {
    {{1.3525, -0.2576, -0.269, -1.4366},
     {-0.767, 0.0007, 1.2734, -0.1233},
     {2.8, 0.6004, 1.2375, 1.0},
     {1.8734, 0.6297, 0.9738, 0.2809},
     {0.0356, -0.1246, -0.5718, 0.9938}},
    {{-1.2219, -0.773, 1.4148, 1.1016},
     {-0.2054, 0.0367, -3.9128, 0.9156},
     {6.975, 0.1774, 6.4477, -0.1239},
     {-1.5798, -0.5081, -1.7812, 0.108},
     {0.2624, 0.0672, -0.219, -0.4285}},
    {{-1.1, -0.2515, 0.8952, 0.0156},
     {0.2782, -0.1812, -4.5, 1.1766},
     {24.7219, -13.0812, -37.7, 34.8438},
     {-5.0, 1.5218, 3.9229, -2.6204},
     {-0.0156, 0.1597, 0.4199, -0.5562}},
    {{-0.5484, -0.6654, -0.2672, 0.7117},
     {0.7234, -0.6219, -5.6812, 2.6297},
     {33.3389, -18.3, -62.25, 52.0781},
     {-3.5, 0.0016, 1.1477, 0.1062},
     {0.4659, -0.3296, -0.0876, -0.0329}},
    {{-0.6, -0.3566, -2.5, 2.325},
     {0.2937, 0.0496, -5.6812, 1.8415},
     {21.0, -4.7656, -21.5906, 7.2492},
     {-3.5, -0.1554, 1.4062, 0.3988},
     {0.0032, 0.0766, -0.0656, -0.1294}},
    {{-1.0156, -0.367, 1.0078, 1.4051},
     {0.2875, -0.5328, -3.85, 3.375},
     {14.0, -0.9999, -7.1406, 7.5469},
     {-3.4, -0.1078, -1.075, 1.5702},
     {-0.0672, 0.4016, 0.3017, -0.4844}},
    {{-1.0, 0.0211, 0.5025, -0.5119},
     {-0.3, 0.1922, 0.7023, -1.6317},
     {19.0, -5.0, 1.2438, -1.9094},
     {-4.0, 0.025, 0.3844, 0.2656},
     {1.0468, -0.3788, -2.4517, 1.4656}},
    {{-1.05, 0.0289, 0.426, 0.359},
     {-0.325, 0.1156, 0.7781, 0.0025},
     {31.0625, -14.5, -46.1148, 55.375},
     {-7.2312, 0.405, 13.35, 0.6234},
     {1.5, -0.6426, 1.8564, 0.5636}},
};
// Perez, Ineichen, Seals, Michalsky and Stewart (1990), table 4: per clearness bin the
// efficacy coefficients a, b, c, d of the diffuse horizontal and the direct normal light.
constexpr double kDiffuseEfficacy[8][4] = {{97.24, -0.46, 12.00, -8.91},   {107.22, 1.15, 0.59, -3.95},
                                           {104.97, 2.96, -5.53, -8.77},   {102.39, 5.59, -13.95, -13.90},
                                           {100.71, 5.94, -22.75, -23.74}, {106.42, 3.83, -36.15, -28.83},
                                           {141.88, 1.90, -53.24, -14.03}, {152.23, 0.35, -45.27, -7.98}};
constexpr double kDirectEfficacy[8][4] = {
    {57.20, -4.55, -2.98, 117.12}, {98.99, -3.46, -1.21, 12.38},   {109.83, -4.90, -1.71, -8.81}, {110.34, -5.84, -1.99, -4.56},
    {106.36, -3.97, -1.75, -6.16}, {107.19, -1.25, -1.51, -26.73}, {105.75, 0.77, -1.26, -34.44}, {101.18, 1.58, -1.10, -8.29}};
// The clearness bins' lower bounds (the last runs to 12.01, the model's limit).
constexpr double kClearnessBins[8] = {1, 1.065, 1.23, 1.5, 1.95, 2.8, 4.5, 6.2};
constexpr double kMaxClearness = 12.01, kMinBrightness = 0.01, kMaxBrightness = 0.6;

int clearness_bin(double epsilon) {
  int k = 0;
  while (k < 7 && epsilon >= kClearnessBins[k + 1]) ++k;
  return k;
}

}  // namespace

std::span<const CieSkyType> cie_sky_types() { return kTypes; }

const CieSkyType& cie_sky_type(int t) {
  if (t < 1 || t > 15) throw std::invalid_argument("CIE sky type " + std::to_string(t) + " is not one of 1 to 15");
  return kTypes[t - 1];
}

double shape_gradation(const SkyShape& f, double s) {
  s = std::max(s, f.s_min);
  return s > 0 ? std::max(0.0, 1 + f.a * std::exp(f.b / s)) : 1.0;
}

double shape_indicatrix(const SkyShape& f, double chi) {
  const double c = std::cos(chi);
  return std::max(0.0, 1 + f.c * (std::exp(f.d * chi) - f.offset) + f.e * c * c);
}

double cie_gradation(const CieSkyType& t, double s) { return shape_gradation(shape_of(t), s); }
double cie_indicatrix(const CieSkyType& t, double chi) { return shape_indicatrix(shape_of(t), chi); }

SkyShape sky_shape_of(const Light& sky) {
  if (sky.sky_model == Light::SkyModel::Perez) {
    const auto& p = sky.perez;
    return {p[0], p[1], p[2], p[3], p[4], 0, 0.05};
  }
  return shape_of(kTypes[std::clamp(sky.cie_type, 1, 15) - 1]);
}

double sky_shape(const Light& sky, const Vec3& w) {
  const SkyShape f = sky_shape_of(sky);
  const double s = std::clamp(dot(w, sky.direction), 0.0, 1.0);
  const double chi = std::acos(std::clamp(dot(w, sky.sun), -1.0, 1.0));
  return shape_gradation(f, s) * shape_indicatrix(f, chi);
}

double cie_shape(const Light& sky, const Vec3& w) { return sky_shape(sky, w); }

double cie_shape_integral(const Light& sky) { return sky_shape_integral(sky); }

double sky_shape_integral(const Light& sky) { return sky_shape_integral(sky, 512, 1024); }

double sky_shape_integral(const Light& sky, int rows, int cols) {
  // Cells of equal solid angle: s = cos Z in rows, the azimuth in columns, about the zenith
  // in any frame (the integral does not depend on it). A cell's cosine to the sun is
  // r (cos ph (u . sun) + sin ph (v . sun)) + s (z . sun), the columns' cos ph and sin ph
  // computed once.
  const Vec3 z = sky.direction;
  const Vec3 t0 = std::abs(z.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  const Vec3 u = (1 / length(t0 - dot(t0, z) * z)) * (t0 - dot(t0, z) * z), v = cross(z, u);
  const SkyShape type = sky_shape_of(sky);
  const double us = dot(u, sky.sun), vs = dot(v, sky.sun), zs = dot(z, sky.sun);
  std::vector<double> cs(static_cast<std::size_t>(cols)), sn(static_cast<std::size_t>(cols));
  for (int j = 0; j < cols; ++j) {
    const double ph = 2 * pi * (j + 0.5) / cols;
    cs[static_cast<std::size_t>(j)] = std::cos(ph) * us;
    sn[static_cast<std::size_t>(j)] = std::sin(ph) * vs;
  }
  double sum = 0;
  for (int i = 0; i < rows; ++i) {
    const double s = (i + 0.5) / rows, r = std::sqrt(std::max(0.0, 1 - s * s));
    const double grad = shape_gradation(type, s);
    double row = 0;
    for (std::size_t j = 0; j < cs.size(); ++j)
      row += shape_indicatrix(type, std::acos(std::clamp(r * (cs[j] + sn[j]) + s * zs, -1.0, 1.0)));
    sum += grad * s * row;
  }
  return sum * (2 * pi / (static_cast<double>(rows) * cols));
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

double sky_shape_bound(const SkyShape& f, double s0, double s1, double chi0, double chi1) {
  // The gradation is monotone in s whatever a's and b's signs (held at 0 or above, it
  // stays so); the indicatrix's exponential term is monotone in chi, its cos^2 term has
  // its largest (e > 0) or smallest (e < 0) value over the range in closed form.
  const double grad = std::max(shape_gradation(f, std::max(s0, 0.0)), shape_gradation(f, std::min(s1, 1.0)));
  chi0 = std::max(chi0, 0.0);
  chi1 = std::min(chi1, pi);
  const double ex = std::max(f.c * (std::exp(f.d * chi0) - f.offset), f.c * (std::exp(f.d * chi1) - f.offset));
  const double ind = std::max(0.0, 1 + ex + f.e * (f.e >= 0 ? max_cos2(chi0, chi1) : min_cos2(chi0, chi1)));
  return grad * ind;
}

double perez_diffuse_efficacy(double epsilon, double delta, double zenith, double water) {
  const double* k = kDiffuseEfficacy[clearness_bin(epsilon)];
  return k[0] + k[1] * water + k[2] * std::cos(zenith) + k[3] * std::log(delta);
}

double perez_direct_efficacy(double epsilon, double delta, double zenith, double water) {
  const double* k = kDirectEfficacy[clearness_bin(epsilon)];
  return std::max(0.0, k[0] + k[1] * water + k[2] * std::exp(5.73 * zenith - 5) + k[3] * delta);
}

std::array<double, 5> perez_coefficients(double zenith, double epsilon, double delta) {
  if (epsilon > 1.065 && epsilon < 2.8) delta = std::max(delta, 0.2);  // as gendaylit (the model's low-brightness fix)
  const int bin = clearness_bin(epsilon);
  const auto& x = kPerezLuminance[bin];
  std::array<double, 5> c{};
  for (std::size_t i = 0; i < 5; ++i) c[i] = x[i][0] + x[i][1] * zenith + delta * (x[i][2] + x[i][3] * zenith);
  if (bin == 0) {  // the overcast bin's c and d
    c[2] = std::exp(std::pow(delta * (x[2][0] + x[2][1] * zenith), x[2][2])) - x[2][3];
    c[3] = -std::exp(delta * (x[3][0] + x[3][1] * zenith)) + x[3][2] + delta * x[3][3];
  }
  return c;
}

PerezSky perez_sky(const PerezInput& in) {
  auto bad = [](const std::string& what) { return std::invalid_argument("Perez sky: " + what); };
  if (!(in.sun_zenith_deg >= 0 && in.sun_zenith_deg <= 90))
    throw bad("the sun's zenith angle " + std::to_string(in.sun_zenith_deg) + " is not in [0, 90] degrees (the sun is down)");
  if (in.day_of_year < 1 || in.day_of_year > 366)
    throw bad("day of the year " + std::to_string(in.day_of_year) + " is not in 1 to 366");
  if (!(in.diffuse_horizontal > 0) || !std::isfinite(in.diffuse_horizontal))
    throw bad("the diffuse horizontal value " + std::to_string(in.diffuse_horizontal) + " must be > 0");
  if (!(in.direct_normal >= 0) || !std::isfinite(in.direct_normal))
    throw bad("the direct normal value " + std::to_string(in.direct_normal) + " must be >= 0");
  if (!(in.precipitable_water >= 0 && in.precipitable_water < 20))
    throw bad("precipitable water " + std::to_string(in.precipitable_water) + " cm is not in [0, 20)");
  const double Z = in.sun_zenith_deg * pi / 180, k = 1.041 * Z * Z * Z;
  // Kasten's relative air mass, and the extraterrestrial normal irradiance of the day
  // (1367 W/m^2 times Spencer's eccentricity correction).
  const double air_mass = 1 / (std::cos(Z) + 0.15 * std::pow(93.885 - in.sun_zenith_deg, -1.253));
  const double day = 2 * pi * (in.day_of_year - 1) / 365;
  const double e0 =
      1.00011 + 0.034221 * std::cos(day) + 0.00128 * std::sin(day) + 0.000719 * std::cos(2 * day) + 0.000077 * std::sin(2 * day);
  PerezSky out;
  auto parameters = [&](double dh, double dn) {
    out.epsilon = std::clamp(((dh + dn) / dh + k) / (1 + k), 1.0, std::nextafter(kMaxClearness, 0.0));
    out.delta = std::clamp(dh * air_mass / (1367 * e0), kMinBrightness, kMaxBrightness);
  };
  const double W = in.precipitable_water;
  if (!in.illuminance) {
    out.diffuse_horizontal_irradiance = in.diffuse_horizontal;
    out.direct_normal_irradiance = in.direct_normal;
    parameters(in.diffuse_horizontal, in.direct_normal);
  } else {
    // The irradiances whose efficacies give the illuminances: a fixed point, from the
    // extraterrestrial ratio (127500 lx to 1367 W/m^2); it settles in a few steps.
    double dh = in.diffuse_horizontal * 1367 / 127500, dn = in.direct_normal * 1367 / 127500;
    for (int step = 0; step < 50; ++step) {
      parameters(dh, dn);
      const double kd = perez_diffuse_efficacy(out.epsilon, out.delta, Z, W),
                   kn = perez_direct_efficacy(out.epsilon, out.delta, Z, W);
      const double dh2 = kd > 1 ? in.diffuse_horizontal / kd : dh, dn2 = kn > 1 ? in.direct_normal / kn : 0;
      const bool settled = std::abs(dh2 - dh) < 1e-9 * (1 + dh) && std::abs(dn2 - dn) < 1e-9 * (1 + dn);
      dh = dh2;
      dn = dn2;
      if (settled) break;
    }
    out.diffuse_horizontal_irradiance = dh;
    out.direct_normal_irradiance = dn;
    parameters(dh, dn);
  }
  out.diffuse_horizontal_illuminance =
      in.illuminance ? in.diffuse_horizontal : in.diffuse_horizontal * perez_diffuse_efficacy(out.epsilon, out.delta, Z, W);
  out.direct_normal_illuminance =
      in.illuminance ? in.direct_normal : in.direct_normal * perez_direct_efficacy(out.epsilon, out.delta, Z, W);
  out.coefficients = perez_coefficients(Z, out.epsilon, out.delta);
  return out;
}

}  // namespace qmcrad::scene
