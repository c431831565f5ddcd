#include "qmcrad/scene/geometry.hpp"

#include <gtest/gtest.h>

namespace sc = qmcrad::scene;

TEST(Geometry, TriangleFrameOfAUnitRightTriangle) {
  const auto f = sc::triangle_frame({0, 0, 0}, {1, 0, 0}, {0, 1, 0});
  EXPECT_DOUBLE_EQ(f.area, 0.5);
  EXPECT_EQ(f.normal, (sc::Vec3{0, 0, 1}));  // counter-clockwise seen from +z
  const auto g = sc::triangle_frame({0, 0, 0}, {0, 1, 0}, {1, 0, 0});
  EXPECT_EQ(g.normal, (sc::Vec3{0, 0, -1}));
}

TEST(Geometry, SliverKeepsItsArea) {
  // Height 1e-9 over a base of 1: area 5e-10. Relative error 1e-6 allows for the
  // cancellation in cross products of nearly parallel edges (about 1e-16 / 1e-9 relative).
  for (double x : {0.0, 0.3, 1.0, 7.0}) {
    const auto f = sc::triangle_frame({0, 0, 0}, {1, 0, 0}, {x, 1e-9, 0});
    EXPECT_NEAR(f.area / 5e-10, 1.0, 1e-6) << x;
    EXPECT_NEAR(f.normal.z, 1.0, 1e-12) << x;
  }
}

TEST(Geometry, DegenerateTriangleHasNoNormal) {
  const auto f = sc::triangle_frame({0, 0, 0}, {1, 1, 1}, {2, 2, 2});
  EXPECT_EQ(f.area, 0.0);
  EXPECT_EQ(f.normal, (sc::Vec3{}));
}
