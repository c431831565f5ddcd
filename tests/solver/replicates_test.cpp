#include "qmcrad/solver/replicates.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace sc = qmcrad::scene;
namespace sv = qmcrad::solver;

TEST(Replicates, StudentQuantiles) {
  EXPECT_DOUBLE_EQ(sv::student_t_975(1), 12.706);
  EXPECT_DOUBLE_EQ(sv::student_t_975(7), 2.365);
  EXPECT_NEAR(sv::student_t_975(120), 1.980, 2e-3);  // tables: 1.980
  EXPECT_THROW(sv::student_t_975(0), std::invalid_argument);
}

TEST(Replicates, IntervalCoversTheTruthAtTheStatedRate) {
  // Two triangles of area 1 and 3 whose replicates are the truth (1, 2) plus Gaussian
  // noise of standard deviation 0.1 per channel. The half-width must come out near
  // t s / sqrt(R) with s = 0.1 sqrt(3) (Euclidean over RGB), and the mean near the truth.
  sc::SceneDescription s_d;
  s_d.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 2, 0}, {0, 0, 1}, {3, 0, 1}, {0, 2, 1}};
  s_d.triangles = {{0, 1, 2}, {3, 4, 5}};
  s_d.materials = {{"m", sc::MaterialKind::Diffuse, {0.5, 0.5, 0.5}, {1, 1, 1}}};
  s_d.triangle_material = {0, 0};
  sc::Scene s(std::move(s_d));
  std::mt19937_64 rng(9);
  std::normal_distribution<double> noise(0, 0.1);
  const std::size_t r = 400;
  std::vector<std::vector<sc::Color>> rep(r);
  for (auto& x : rep) {
    x.push_back({1 + noise(rng), 1 + noise(rng), 1 + noise(rng)});
    x.push_back({2 + noise(rng), 2 + noise(rng), 2 + noise(rng)});
  }
  const auto e = sv::estimate_from_replicates(s, rep);
  const double expected = sv::student_t_975(399) * 0.1 * std::sqrt(3.0) / std::sqrt(400.0);
  EXPECT_NEAR(e.half_width, expected, 0.1 * expected);  // the sample deviation of 400 draws: within 10%
  const double relative = expected * 4 / (1 * std::sqrt(3.0) + 3 * 2 * std::sqrt(3.0));
  EXPECT_NEAR(e.relative_half_width, relative, 0.1 * relative);
  EXPECT_NEAR(e.mean[0].g, 1.0, 4 * 0.1 / std::sqrt(400.0));
  EXPECT_NEAR(e.mean[1].b, 2.0, 4 * 0.1 / std::sqrt(400.0));
  EXPECT_THROW(sv::estimate_from_replicates(s, {rep[0]}), std::invalid_argument);
}
