// Adaptive termination: dE on constructed estimates, and the stopping rule's window.

#include "qmcrad/solver/stopping.hpp"

#include <gtest/gtest.h>

#include "helpers.hpp"

namespace sc = qmcrad::scene;
namespace sv = qmcrad::solver;

namespace {

sc::Scene cube() { return qmcrad::test::data_scene("cube"); }

}  // namespace

TEST(DeltaEStop, DeltaEIsTheAreaWeightedDistanceOverTheLightsEmission) {
  const sc::Scene s = cube();
  const std::size_t k = s.triangle_count();
  std::vector<sc::Color> a(k), b(k);
  double light_area = 0, total_area = 0;
  for (std::size_t t = 0; t < k; ++t) {
    total_area += s.area()[t];
    if (s.material_of(t).emission.max() > 0) light_area += s.area()[t];
  }
  ASSERT_GT(light_area, 0);
  EXPECT_EQ(sv::delta_e(s, a, a), 0);
  // Every triangle off by (0.03, 0, 0.04): distance 0.05 everywhere; the lights emit
  // (1, 1, 1), |L0| = sqrt(3).
  for (auto& c : b) c = {0.03, 0, 0.04};
  EXPECT_NEAR(sv::delta_e(s, a, b), 0.05 * total_area / (std::sqrt(3.0) * light_area), 1e-14);
  // Symmetric.
  EXPECT_DOUBLE_EQ(sv::delta_e(s, a, b), sv::delta_e(s, b, a));
}

TEST(DeltaEStop, StopsAfterTWindowsInARowBelowEpsilon) {
  using H = std::vector<double>;
  // history[w] compares windows w + 1 and w + 2: the first two in a row below 0.1 are
  // w = 3, 4 (w = 1 alone is broken by 0.2), so the rule stops after window 6.
  EXPECT_EQ(sv::DeltaEStop::windows_to_stop(H{0.5, 0.05, 0.2, 0.05, 0.01, 0.5}, 0.1, 2), std::size_t{6});
  EXPECT_EQ(sv::DeltaEStop::windows_to_stop(H{0.05}, 0.1, 1), std::size_t{2});
  EXPECT_FALSE(sv::DeltaEStop::windows_to_stop(H{0.05, 0.2, 0.05}, 0.1, 2));
  EXPECT_FALSE(sv::DeltaEStop::windows_to_stop(H{}, 0.1, 1));
  // Exactly epsilon is not below it.
  EXPECT_FALSE(sv::DeltaEStop::windows_to_stop(H{0.1, 0.1}, 0.1, 1));
}

TEST(DeltaEStop, TheRuleFedOnlineAgreesWithTheHistory) {
  const sc::Scene s = cube();
  const std::size_t k = s.triangle_count();
  sv::DeltaEStop stop(0.01, 2);
  // Estimates converging like 1/w: dE falls below 0.01 at some window.
  std::size_t stopped = 0;
  for (std::size_t w = 1; w < 1000 && !stopped; ++w) {
    std::vector<sc::Color> e(k, sc::Color{1.0 / static_cast<double>(w), 0, 0});
    if (stop.add(s, e)) stopped = w;
  }
  ASSERT_GT(stopped, 0u);
  EXPECT_EQ(stop.history().size(), stopped - 1);
  EXPECT_EQ(sv::DeltaEStop::windows_to_stop(stop.history(), 0.01, 2), stopped);
}
