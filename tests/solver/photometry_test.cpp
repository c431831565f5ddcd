// Photometry: the convention's values, the furnace's uniform illuminance, the summaries.

#include "qmcrad/solver/photometry.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "qmcrad/qmc/sequence.hpp"

#include "helpers.hpp"

namespace sc = qmcrad::scene;
namespace sv = qmcrad::solver;
namespace qmc = qmcrad::qmc;
using qmcrad::test::data_scene;
using qmcrad::test::solve;

TEST(Photometry, TheConventionsValues) {
  // Rec.709's Y weights sum to 1: white radiance 1 is 179 cd/m^2.
  EXPECT_NEAR(sv::luminance_cd({1, 1, 1}), 179, 1e-12);
  EXPECT_NEAR(sv::illuminance_lux({M_PI, M_PI, M_PI}), 179 * M_PI, 1e-9);
  EXPECT_NEAR(sv::luminance_cd({0, 1, 0}), 179 * 0.7152, 1e-12);
}

TEST(Photometry, TheFurnaceIsUniformAtTheConventionsValue) {
  // The closed furnace, L = 1 everywhere: every element receives radiance 1 from its
  // whole hemisphere, E = pi per channel, 179 pi = 562.3 lx. Truncated walks of M = 29
  // segments leave 0.5^31 of the series out (5e-10); 2^18 Sobol paths over 12 triangles
  // leave each one within 0.5% (the per-triangle error of the furnace at these paths is
  // ~1e-3, test Particle.FurnaceConvergesPerTriangleForEverySequence).
  sc::Scene cube = data_scene("cube");
  sc::make_analytic(cube, {0.5, 0.5, 0.5}, {0.5, 0.5, 0.5});
  const sv::Solution sol = solve(cube, qmc::SequenceKind::Sobol, 1 << 18, 29);
  const sv::Photometry p = sv::photometry(sol, cube);
  const double want = 179 * M_PI;
  EXPECT_NEAR(p.all.e_mean, want, 5e-4 * want);
  EXPECT_GT(p.all.e_min, 0.995 * want);
  EXPECT_LT(p.all.e_max, 1.005 * want);
  EXPECT_GT(p.all.u0, 0.99);
  EXPECT_NEAR(p.all.l_mean, 179, 179 * 5e-4);  // L = 1
  EXPECT_EQ(p.all.elements, 12u);
  EXPECT_NEAR(p.all.area, 6, 1e-12);
  // By material: the light's two triangles and the white rest, each as uniform.
  ASSERT_EQ(p.by_material.size(), 2u);
  for (const auto& m : p.by_material) EXPECT_NEAR(m.e_mean, want, 5e-3 * want) << m.name;
  // The cube names no surfaces: one, its file's name.
  ASSERT_EQ(p.by_surface.size(), 1u);
  EXPECT_EQ(p.by_surface[0].name, "cube");
  const std::string csv = sv::photometry_csv(p);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "kind,name,elements,area_m2,illuminance_min_lux,illuminance_mean_lux,illuminance_max_lux,uniformity_u0,luminance_"
            "mean_cd_m2");
  EXPECT_NE(csv.find("\nsurface,cube,12,6,"), std::string::npos) << csv;
}

TEST(Photometry, OfficeSurfacesAreTheObjectsTheFileNames) {
  // data/scenes/office names its objects (OBJ g): the desk's top is one surface.
  sc::Scene office = data_scene("office");
  const sv::Solution sol = solve(office, qmc::SequenceKind::Sobol, 1 << 14, 5);
  const sv::Photometry p = sv::photometry(sol, office);
  bool desk = false;
  for (const auto& s : p.by_surface) desk = desk || s.name == "desk top";
  EXPECT_TRUE(desk);
  double area = 0;
  for (const auto& s : p.by_surface) area += s.area;
  EXPECT_NEAR(area, p.all.area, 1e-9 * p.all.area);  // the surfaces partition the scene
}
