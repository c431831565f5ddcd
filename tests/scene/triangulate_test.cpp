#include "qmcrad/scene/triangulate.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace sc = qmcrad::scene;

namespace {

double signed_area_z(const std::vector<sc::Vec3>& p, const std::array<std::uint32_t, 3>& t) {
  return 0.5 * sc::cross(p[t[1]] - p[t[0]], p[t[2]] - p[t[0]]).z;
}

}  // namespace

TEST(Triangulate, ConcaveStarKeepsAreaAndWinding) {
  // A 10-point star (concave), counter-clockwise in z = 0: area by the shoelace formula.
  std::vector<sc::Vec3> p;
  for (int k = 0; k < 10; ++k) {
    const double r = k % 2 ? 0.4 : 1.0, a = 2 * M_PI * k / 10;
    p.push_back({r * std::cos(a), r * std::sin(a), 0});
  }
  double shoelace = 0;
  for (std::size_t k = 0; k < 10; ++k) shoelace += 0.5 * sc::cross(p[k], p[(k + 1) % 10]).z;
  std::vector<std::uint32_t> poly{0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
  bool fell_back = true;
  const auto tris = sc::triangulate_polygon(p, poly, &fell_back);
  EXPECT_FALSE(fell_back);
  ASSERT_EQ(tris.size(), 8u);
  double sum = 0;
  for (const auto& t : tris) {
    const double a = signed_area_z(p, t);
    EXPECT_GT(a, 0) << "every triangle keeps the counter-clockwise winding";
    sum += a;
  }
  EXPECT_NEAR(sum, shoelace, 1e-12);
}

TEST(Triangulate, ClockwisePolygonInAnotherPlaneStaysClockwise) {
  // The L shape in the x = 3 plane, wound so that its normal is -x.
  std::vector<sc::Vec3> p{{3, 0, 0}, {3, 0, 2}, {3, 1, 2}, {3, 1, 1}, {3, 2, 1}, {3, 2, 0}};
  std::vector<std::uint32_t> poly{0, 1, 2, 3, 4, 5};
  const auto tris = sc::triangulate_polygon(p, poly);
  ASSERT_EQ(tris.size(), 4u);
  double sum = 0;
  for (const auto& t : tris) {
    const sc::Vec3 n = sc::cross(p[t[1]] - p[t[0]], p[t[2]] - p[t[0]]);
    EXPECT_LT(n.x, 0);
    sum += 0.5 * sc::length(n);
  }
  EXPECT_NEAR(sum, 3.0, 1e-12);
}

TEST(Triangulate, DegeneratePolygonFallsBackAndSaysSo) {
  // Collinear points have no ear. (A self-intersecting polygon is not detected here: ear
  // clipping returns some triangulation, and validation reports the self-intersection.)
  std::vector<sc::Vec3> p{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}};
  std::vector<std::uint32_t> poly{0, 1, 2, 3};
  bool fell_back = false;
  const auto tris = sc::triangulate_polygon(p, poly, &fell_back);
  EXPECT_EQ(tris.size(), 2u);
  EXPECT_TRUE(fell_back);
}
