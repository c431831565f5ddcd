// The element hierarchy: 4-way midpoint subdivision in barycentric coordinates, the
// address of a point, and the partition rule the solution file shares.

#include "qmcrad/solver/elements.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace sv = qmcrad::solver;

namespace {

// Whether w lies in the element (its corners' convex hull), within rounding.
bool inside(const sv::Element& e, const sv::Barycentric& w) {
  const auto c = sv::element_corners(e);
  // Solve w = x c0 + y c1 + z c2 with x + y + z = 1 on the first two coordinates.
  const double a = c[0][0] - c[2][0], b = c[1][0] - c[2][0], d = c[0][1] - c[2][1], f = c[1][1] - c[2][1];
  const double det = a * f - b * d;
  const double x = ((w[0] - c[2][0]) * f - b * (w[1] - c[2][1])) / det;
  const double y = (a * (w[1] - c[2][1]) - d * (w[0] - c[2][0])) / det;
  // 1e-12: the corners are exact dyadic fractions; only the solve above rounds.
  return x >= -1e-12 && y >= -1e-12 && 1 - x - y >= -1e-12;
}

}  // namespace

TEST(Elements, ChildrenQuarterTheTriangleAndKeepItsWinding) {
  for (std::uint64_t child = 0; child < 4; ++child) {
    const auto c = sv::element_corners({0, 1, child});
    const double area = (c[1][1] - c[0][1]) * (c[2][2] - c[0][2]) - (c[2][1] - c[0][1]) * (c[1][2] - c[0][2]);
    EXPECT_DOUBLE_EQ(area, 0.25) << child;  // the parent's is 1 in the (w1, w2) plane, positive: same winding
  }
  EXPECT_DOUBLE_EQ(sv::area_fraction({0, 3, 17}), 1.0 / 64);
}

TEST(Elements, EveryPointFindsTheElementThatHoldsIt) {
  // Triangle 0 refined unevenly (levels 1 to 3), triangle 1 whole, triangle 2 at level 2.
  std::vector<sv::Element> e{{0, 1, 0},        {0, 2, 0b0100},   {0, 3, 0b010100}, {0, 3, 0b010101},
                             {0, 3, 0b010110}, {0, 3, 0b010111}, {0, 2, 0b0110},   {0, 2, 0b0111},
                             {0, 1, 2},        {0, 1, 3},        {1, 0, 0}};
  for (std::uint64_t p = 0; p < 16; ++p) e.push_back({2, 2, p});
  const sv::ElementMesh mesh(e, 3);
  EXPECT_EQ(mesh.size(), e.size());
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  for (int k = 0; k < 20000; ++k) {
    double a = u(rng), b = u(rng);
    if (a + b > 1) a = 1 - a, b = 1 - b;
    const sv::Barycentric w{1 - a - b, a, b};
    for (std::uint32_t t = 0; t < 3; ++t) {
      const std::uint32_t i = mesh.locate(t, w);
      ASSERT_GE(i, mesh.first(t));
      ASSERT_LT(i, mesh.first(t + 1));
      ASSERT_TRUE(inside(mesh.elements()[i], w)) << "triangle " << t << " point " << w[0] << " " << w[1] << " " << w[2];
    }
  }
  // Corners and edges find an element deterministically (ties go to the lower child).
  EXPECT_EQ(mesh.locate(0, {1, 0, 0}), 0u);
  EXPECT_EQ(mesh.locate(0, {0.5, 0.5, 0}), 0u);
  EXPECT_EQ(mesh.locate(1, {0, 0, 1}), mesh.first(1));
}

TEST(Elements, TheGridFindsTheDescentsElement) {
  // locate() finds a point's path at levels up to 8 from the level's grid of cells; it must
  // be the element descend() gives, for every point: random ones, ones on the grid's lines
  // (where descend's ties decide), and Embree-like float barycentrics, level by level.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  for (std::uint8_t level = 1; level <= 9; ++level) {
    const sv::ElementMesh mesh = sv::ElementMesh::uniform(1, level);
    const double cells = std::ldexp(1.0, level);
    for (int k = 0; k < 20000; ++k) {
      double a = u(rng), b = u(rng);
      if (a + b > 1) a = 1 - a, b = 1 - b;
      switch (k % 5) {
        case 1: a = std::floor(a * cells) / cells; break;  // on a line w1 = i / 2^level
        case 2: b = std::floor(b * cells) / cells; break;
        case 3: b = std::max(0.0, std::floor((a + b) * cells) / cells - a); break;  // on a line w1 + w2 = k / 2^level
        case 4: a = static_cast<float>(a), b = static_cast<float>(b); break;
        default: break;
      }
      sv::Barycentric w{1 - a - b, a, b}, d = w;
      std::uint64_t path = 0;
      for (unsigned l = 0; l < level; ++l) path = (path << 2) | sv::descend(d);
      ASSERT_EQ(mesh.locate(0, w), path) << "level " << int{level} << " point " << a << " " << b;
    }
    // Just outside the hypotenuse (w0 < 0, as a caller's rounding may give): the descent's
    // answer too, not a cell the grid does not have.
    for (const double a : {0.1, 0.5, 0.9}) {
      const sv::Barycentric w{-1e-6, a, 1 + 1e-6 - a};
      sv::Barycentric d = w;
      std::uint64_t path = 0;
      for (unsigned l = 0; l < level; ++l) path = (path << 2) | sv::descend(d);
      EXPECT_EQ(mesh.locate(0, w), path) << "level " << int{level} << " outside at " << a;
    }
  }
}

TEST(Elements, UniformMeshesAndThePartitionRule) {
  const sv::ElementMesh m = sv::ElementMesh::uniform(5, 3);
  EXPECT_EQ(m.size(), 5u * 64);
  EXPECT_EQ(sv::partition_error(m.elements(), 5), "");
  EXPECT_EQ(sv::ElementMesh::whole(4).size(), 4u);
  std::vector<sv::Element> gap{{0, 1, 0}, {0, 1, 1}, {0, 1, 3}};
  EXPECT_NE(sv::partition_error(gap, 1).find("element 2 does not start where the one before ends"), std::string::npos);
  EXPECT_THROW(sv::ElementMesh(gap, 1), std::invalid_argument);
  EXPECT_NE(sv::partition_error({{0, 32, 0}}, 1).find("has level 32"), std::string::npos);
  EXPECT_THROW(sv::ElementMesh::uniform(1, 32), std::invalid_argument);
}
