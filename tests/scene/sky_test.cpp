// The CIE general standard skies (scene/sky.hpp, src/sky.cpp) and sky_radiance.

#include "qmcrad/scene/sky.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "qmcrad/scene/scene.hpp"

namespace sc = qmcrad::scene;
using std::numbers::pi;

namespace {

// ISO 15469's parameters, typed again from the standard's table for the test.
struct Abcde {
  double a, b, c, d, e;
};
constexpr Abcde kIso[15] = {{4, -0.7, 0, -1, 0},        {4, -0.7, 2, -1.5, 0.15},  {1.1, -0.8, 0, -1, 0},
                            {1.1, -0.8, 2, -1.5, 0.15}, {0, -1, 0, -1, 0},         {0, -1, 2, -1.5, 0.15},
                            {0, -1, 5, -2.5, 0.3},      {0, -1, 10, -3, 0.45},     {-1, -0.55, 2, -1.5, 0.15},
                            {-1, -0.55, 5, -2.5, 0.3},  {-1, -0.55, 10, -3, 0.45}, {-1, -0.32, 10, -3, 0.45},
                            {-1, -0.32, 16, -3, 0.3},   {-1, -0.15, 16, -3, 0.3},  {-1, -0.15, 24, -2.8, 0.15}};

// L / Lz by the standard's formula, zenith angles Z (element) and Zs (sun), chi between them.
double iso_relative(const Abcde& p, double Z, double Zs, double chi) {
  const auto phi = [&](double z) { return 1 + p.a * std::exp(p.b / std::cos(z)); };
  const auto f = [&](double x) {
    return 1 + p.c * (std::exp(p.d * x) - std::exp(p.d * pi / 2)) + p.e * std::cos(x) * std::cos(x);
  };
  return f(chi) * phi(Z) / (f(Zs) * phi(0));
}

sc::Vec3 dir(double zenith, double azimuth) {  // z up
  return {std::sin(zenith) * std::cos(azimuth), std::sin(zenith) * std::sin(azimuth), std::cos(zenith)};
}

// Sky light l as a Scene makes it (its sky_scale derived), over a triangle.
sc::Light derived(const sc::Light& l) {
  sc::SceneDescription d;
  d.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  d.triangles = {{0, 1, 2}};
  d.triangle_material = {0};
  d.materials = {sc::Material{}};
  d.light_sources = {l};
  return sc::Scene(std::move(d)).light_sources()[0];
}

// The sky's irradiance on a horizontal plane by nz x na midpoints in zenith angle and
// azimuth (not in cos Z: another rule than the one that normalised it).
double horizontal_irradiance(const sc::Light& l, int nz, int na) {
  double sum = 0;
  for (int i = 0; i < nz; ++i) {
    const double Z = (i + 0.5) / nz * pi / 2;
    double row = 0;
    for (int j = 0; j < na; ++j) row += sc::sky_radiance(l, dir(Z, 2 * pi * (j + 0.5) / na)).r;
    sum += row * std::cos(Z) * std::sin(Z);
  }
  return sum * (pi / 2 / nz) * (2 * pi / na);
}

sc::Light cie(int type, double sun_zenith) {
  sc::Light l;
  l.kind = sc::Light::Kind::Sky;
  l.sky_model = sc::Light::SkyModel::Cie;
  l.cie_type = type;
  l.direction = {0, 0, 1};
  l.sun = dir(sun_zenith, 0.7);
  l.irradiance = {100, 100, 100};
  return derived(l);
}

}  // namespace

// Every type's relative luminance, L(w) / L(zenith), is ISO 15469's formula, at 5 x 12
// directions for 4 positions of the sun: the same arithmetic, to rounding (1e-12).
TEST(Sky, EveryCieTypeIsTheStandardsFormula) {
  ASSERT_EQ(sc::cie_sky_types().size(), 15u);
  for (int t = 1; t <= 15; ++t) {
    const Abcde& p = kIso[t - 1];
    const sc::CieSkyType& got = sc::cie_sky_type(t);
    EXPECT_EQ(got.type, t);
    EXPECT_DOUBLE_EQ(got.a, p.a);
    EXPECT_DOUBLE_EQ(got.e, p.e);
    for (const double zs : {0.2, 0.7, 1.1, 1.5}) {
      const sc::Light l = cie(t, zs);
      const double zenith = sc::sky_radiance(l, {0, 0, 1}).r;
      for (int i = 0; i < 5; ++i)
        for (int j = 0; j < 12; ++j) {
          const double Z = 0.05 + 1.5 * i / 4, az = 2 * pi * j / 12;
          const sc::Vec3 w = dir(Z, az);
          const double chi = std::acos(std::clamp(sc::dot(w, l.sun), -1.0, 1.0));
          EXPECT_NEAR(sc::sky_radiance(l, w).r / zenith, iso_relative(p, Z, zs, chi), 1e-12)
              << t << " " << zs << " " << i << " " << j;
        }
    }
  }
  EXPECT_THROW(sc::cie_sky_type(0), std::invalid_argument);
  EXPECT_THROW(sc::cie_sky_type(16), std::invalid_argument);
}

// A CIE sky brings its irradiance to a horizontal plane: the integral of L cos Z, by
// another rule than the one that normalised it (Gauss-Legendre-free: 2000 x 4000 midpoints
// in zenith angle and azimuth, not in cos Z), within 2e-5 (the cusp of the indicatrix at
// the sun is the two rules' largest difference; measured below 5e-6).
TEST(Sky, ACieSkyBringsItsHorizontalIrradiance) {
  for (const int t : {1, 7, 12, 15})
    for (const double zs : {0.3, 1.2}) {
      EXPECT_NEAR(horizontal_irradiance(cie(t, zs), 2000, 4000) / 100, 1, 2e-5) << t << " " << zs;
    }
}

// Below the horizon every sky shows its ground's radiance; the sun's disc its radiance.
TEST(Sky, BelowTheHorizonTheGroundAndTheSunsDisc) {
  sc::Light l = cie(12, 0.5);
  l.ground = {3, 2, 1};
  EXPECT_EQ(sc::sky_radiance(l, {0, 0.6, -0.8}), (sc::Color{3, 2, 1}));
  sc::Light sun;
  sun.kind = sc::Light::Kind::Sun;
  sun.irradiance = {1000, 1000, 1000};
  EXPECT_NEAR(sc::sun_radiance(sun).r * pi * std::sin(sun.angular_radius) * std::sin(sun.angular_radius), 1000, 1e-9);
}

namespace {

sc::Light perez(const sc::PerezSky& p, double sun_zenith) {
  sc::Light l = cie(5, sun_zenith);
  l.sky_model = sc::Light::SkyModel::Perez;
  l.perez = p.coefficients;
  return derived(l);
}

}  // namespace

// The Perez sky's inputs from irradiances: clearness epsilon = ((Dh + In) / Dh + 1.041 Z^3)
// / (1 + 1.041 Z^3) and brightness Delta = Dh m / (1367 E0) with Kasten's air mass and
// Spencer's eccentricity, typed again here; and from illuminances, irradiances whose
// efficacies give them back (the fixed point, to 1e-9).
TEST(Sky, ThePerezSkysClearnessAndBrightness) {
  for (const auto& [zenith, day, dn, dh] : std::initializer_list<std::array<double, 4>>{
           {30, 172, 800, 100}, {60, 355, 300, 200}, {75, 80, 0, 50}, {10, 1, 900, 60}, {85, 200, 100, 30}}) {
    sc::PerezInput in;
    in.sun_zenith_deg = zenith;
    in.day_of_year = static_cast<int>(day);
    in.direct_normal = dn;
    in.diffuse_horizontal = dh;
    in.illuminance = false;
    const sc::PerezSky p = sc::perez_sky(in);
    const double Z = zenith * pi / 180, k = 1.041 * std::pow(Z, 3);
    const double m = 1 / (std::cos(Z) + 0.15 * std::pow(93.885 - zenith, -1.253));
    const double g = 2 * pi * (day - 1) / 365;
    const double e0 =
        1.00011 + 0.034221 * std::cos(g) + 0.00128 * std::sin(g) + 0.000719 * std::cos(2 * g) + 0.000077 * std::sin(2 * g);
    EXPECT_NEAR(p.epsilon, std::min(((dh + dn) / dh + k) / (1 + k), 12.01), 1e-12) << zenith;
    EXPECT_NEAR(p.delta, std::clamp(dh * m / (1367 * e0), 0.01, 0.6), 1e-12) << zenith;
    EXPECT_NEAR(p.diffuse_horizontal_illuminance, dh * sc::perez_diffuse_efficacy(p.epsilon, p.delta, Z, 2),
                1e-9 * p.diffuse_horizontal_illuminance);
    // Back from the illuminances.
    sc::PerezInput lx = in;
    lx.illuminance = true;
    lx.direct_normal = p.direct_normal_illuminance;
    lx.diffuse_horizontal = p.diffuse_horizontal_illuminance;
    const sc::PerezSky q = sc::perez_sky(lx);
    EXPECT_NEAR(q.diffuse_horizontal_irradiance / dh, 1, 1e-9) << zenith;
    if (dn > 0) {
      EXPECT_NEAR(q.direct_normal_irradiance / dn, 1, 1e-9) << zenith;
    }
    for (std::size_t c = 0; c < 5; ++c) EXPECT_NEAR(q.coefficients[c], p.coefficients[c], 1e-9) << zenith << " " << c;
  }
  sc::PerezInput night;
  night.sun_zenith_deg = 95;
  EXPECT_THROW(sc::perez_sky(night), std::invalid_argument);
}

// A Perez sky's luminance is the model's formula, (1 + a exp(b / cos Z)) (1 + c exp(d chi)
// + e cos^2 chi), up to its scale (ratios of directions to rounding), and brings its
// diffuse horizontal irradiance to a horizontal plane (the midpoint rule's 2e-5, as for
// the CIE skies); the particles' bound is above it everywhere (a dense grid of cells).
TEST(Sky, APerezSkyIsTheModelsLuminanceAndBringsItsIrradiance) {
  for (const auto& [zenith, dn, dh] :
       std::initializer_list<std::array<double, 3>>{{30, 800, 100}, {60, 300, 200}, {20, 0, 150}}) {
    sc::PerezInput in;
    in.sun_zenith_deg = zenith;
    in.direct_normal = dn;
    in.diffuse_horizontal = dh;
    in.illuminance = false;
    const sc::PerezSky p = sc::perez_sky(in);
    const sc::Light l = perez(p, zenith * pi / 180);
    const auto& c = p.coefficients;
    auto model = [&](double Z, double chi) {
      return (1 + c[0] * std::exp(c[1] / std::max(std::cos(Z), 0.05))) *
             (1 + c[2] * std::exp(c[3] * chi) + c[4] * std::pow(std::cos(chi), 2));
    };
    const sc::Vec3 ref = dir(0.4, 2.0);
    const double chi_ref = std::acos(sc::dot(ref, l.sun));
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 12; ++j) {
        const sc::Vec3 w = dir((i + 0.5) / 6 * 1.5, 2 * pi * j / 12);
        const double chi = std::acos(std::clamp(sc::dot(w, l.sun), -1.0, 1.0));
        EXPECT_NEAR(sc::sky_radiance(l, w).r / sc::sky_radiance(l, ref).r, model(std::acos(w.z), chi) / model(0.4, chi_ref),
                    1e-12)
            << zenith << " " << i << " " << j;
      }
    EXPECT_NEAR(horizontal_irradiance(l, 1000, 2000) / 100, 1, 2e-5) << zenith;
    const sc::SkyShape f = sc::sky_shape_of(l);
    for (int i = 0; i < 40; ++i)
      for (int j = 0; j < 40; ++j) {
        const double s0 = i / 40.0, s1 = (i + 1) / 40.0, chi0 = j * pi / 40, chi1 = (j + 1) * pi / 40;
        const double bound = sc::sky_shape_bound(f, s0, s1, chi0, chi1);
        for (int k = 0; k <= 4; ++k)
          for (int m = 0; m <= 4; ++m) {
            const double s = s0 + (s1 - s0) * k / 4, chi = chi0 + (chi1 - chi0) * m / 4;
            EXPECT_LE(sc::shape_gradation(f, s) * sc::shape_indicatrix(f, chi), bound * (1 + 1e-12)) << s << " " << chi;
          }
      }
  }
}

// Radiance's gendaylit on skies of every clearness bin (perez_reference.sh made the CSV
// from its output): epsilon and Delta as it prints them (4 decimals: 5e-5), the sun's
// direct normal illuminance (its radiance, 4 digits, times 179 lm/W and the disc's solid
// angle of half-angle 0.2665 degrees: 5e-4 of it) and the coefficients a to e (6 decimals;
// gendaylit's table is in floats and its sun's z has 6 decimals, which moves c, whose
// slope in Z is up to 18, by 3e-5: 1e-4). Measured: epsilon within 2.2e-5 of itself, Delta
// 3.7e-4 (its 4 decimals), the sun 2.4e-4, a to e 1.4e-5. From illuminances (the last two
// rows) gendaylit stops iterating once the irradiances move by less than 10 W/m^2, ours
// at the fixed point; they agree as closely (Delta 2.1e-4, a to e 3.2e-6).
TEST(Sky, ThePerezSkyIsGendaylits) {
  std::ifstream in(std::string(QMCRAD_FIXTURES) + "perez_reference.csv");
  ASSERT_TRUE(in) << "perez_reference.csv";
  std::string line;
  std::getline(in, line);  // the header
  int rows = 0;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) f.push_back(cell);
    ASSERT_EQ(f.size(), 18u) << line;
    static constexpr int kBefore[12] = {0, 31, 59, 90, 120, 151, 181, 212, 243, 273, 304, 334};
    sc::PerezInput p;
    p.day_of_year = kBefore[std::stoi(f[0]) - 1] + std::stoi(f[1]);  // gendaylit's jdate: no leap day
    p.illuminance = f[6] == "L";
    p.direct_normal = std::stod(f[7]);
    p.diffuse_horizontal = std::stod(f[8]);
    p.sun_zenith_deg = std::acos(std::stod(f[9])) * 180 / pi;
    const sc::PerezSky s = sc::perez_sky(p);
    EXPECT_NEAR(s.epsilon, std::stod(f[10]), 5e-5) << line;
    EXPECT_NEAR(s.delta, std::stod(f[11]), 5e-5) << line;
    const double omega = 2 * pi * (1 - std::cos(0.2665 * pi / 180));
    const double direct = std::stod(f[12]) * 179 * omega;
    EXPECT_NEAR(s.direct_normal_illuminance, direct, 5e-4 * direct + 1) << line;
    for (std::size_t k = 0; k < 5; ++k)
      EXPECT_NEAR(s.coefficients[k], std::stod(f[13 + k]), 1e-4) << line << " coefficient " << k;
    ++rows;
  }
  EXPECT_EQ(rows, 14);
}
