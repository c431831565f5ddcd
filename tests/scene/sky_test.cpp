// The CIE general standard skies (scene/sky.hpp, src/sky.cpp) and sky_radiance.

#include "qmcrad/scene/sky.hpp"

#include <cmath>
#include <numbers>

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

sc::Light cie(int type, double sun_zenith) {
  sc::Light l;
  l.kind = sc::Light::Kind::Sky;
  l.sky_model = sc::Light::SkyModel::Cie;
  l.cie_type = type;
  l.direction = {0, 0, 1};
  l.sun = dir(sun_zenith, 0.7);
  l.irradiance = {100, 100, 100};
  sc::SceneDescription d;
  d.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  d.triangles = {{0, 1, 2}};
  d.triangle_material = {0};
  d.materials = {sc::Material{}};
  d.light_sources = {l};
  return sc::Scene(std::move(d)).light_sources()[0];  // with its sky_scale derived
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
      const sc::Light l = cie(t, zs);
      constexpr int nz = 2000, na = 4000;
      double sum = 0;
      for (int i = 0; i < nz; ++i) {
        const double Z = (i + 0.5) / nz * pi / 2;
        double row = 0;
        for (int j = 0; j < na; ++j) row += sc::sky_radiance(l, dir(Z, 2 * pi * (j + 0.5) / na)).r;
        sum += row * std::cos(Z) * std::sin(Z);
      }
      EXPECT_NEAR(sum * (pi / 2 / nz) * (2 * pi / na) / 100, 1, 2e-5) << t << " " << zs;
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
