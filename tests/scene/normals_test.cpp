// Shading normals from a crease angle: flat where the geometry is, the surface's own normal
// where a tessellation approximates a smooth one.

#include "qmcrad/scene/normals.hpp"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "qmcrad/scene/import.hpp"

namespace sc = qmcrad::scene;

namespace {

// A sphere of radius 1 as a UV grid of stacks x slices quads (two triangles each, outward).
// With weld false every triangle has its own three vertices.
sc::Scene sphere(int stacks, int slices, bool weld) {
  sc::SceneDescription s_d;
  auto point = [&](int i, int j) {
    // The seam's and the poles' points exactly equal (sin(pi) is not 0 in doubles).
    if (i == 0 || i == stacks) return sc::Vec3{0, i == 0 ? 1.0 : -1.0, 0};
    const double theta = M_PI * i / stacks, phi = 2 * M_PI * (j % slices) / slices;
    return sc::Vec3{std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi)};
  };
  auto index = [&](int i, int j) {
    if (!weld) {
      s_d.vertices.push_back(point(i, j));
      return static_cast<std::uint32_t>(s_d.vertices.size() - 1);
    }
    return static_cast<std::uint32_t>(i * (slices + 1) + j);
  };
  if (weld)
    for (int i = 0; i <= stacks; ++i)
      for (int j = 0; j <= slices; ++j) s_d.vertices.push_back(point(i, j));
  for (int i = 0; i < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      // Skip the degenerate triangles at the poles.
      if (i > 0) s_d.triangles.push_back({index(i, j), index(i, j + 1), index(i + 1, j)});
      if (i < stacks - 1) s_d.triangles.push_back({index(i, j + 1), index(i + 1, j + 1), index(i + 1, j)});
    }
  s_d.materials = {{"white", sc::MaterialKind::Diffuse, {0.5, 0.5, 0.5}, {}}};
  s_d.triangle_material.assign(s_d.triangles.size(), 0);
  sc::Scene s(std::move(s_d));
  return s;
}

}  // namespace

TEST(ShadingNormals, FollowTheSphereAndKeepFlatFacesFlat) {
  const sc::Scene s = sphere(16, 32, true);
  ASSERT_GT(sc::dot(s.normal()[0], s.vertex(0, 0)), 0);  // the grid's winding faces outward
  const sc::ShadingNormals n = sc::crease_normals(s, 30);
  double face = 0, smooth = 0;
  for (std::size_t t = 0; t < s.triangle_count(); ++t) {
    EXPECT_TRUE(n.smooth[t]);
    for (int k = 0; k < 3; ++k) {
      // The true normal at a corner is its position.
      const sc::Vec3 truth = s.vertex(t, k);
      face = std::max(face, std::acos(std::min(1.0, sc::dot(s.normal()[t], truth))));
      smooth = std::max(smooth, std::acos(std::min(1.0, sc::dot(n.corners[t][static_cast<std::size_t>(k)], truth))));
      EXPECT_NEAR(sc::length(n.corners[t][static_cast<std::size_t>(k)]), 1.0, 1e-12);
    }
  }
  // 11.25-degree slices: the faces are up to ~8 degrees off at their corners; the
  // angle-weighted corner normals within ~1 degree (near the poles, where the grid's
  // triangles are the most uneven).
  EXPECT_GT(face, 5 * M_PI / 180);
  EXPECT_LT(smooth, 1.5 * M_PI / 180);
  // Interpolated inside a triangle: unit length.
  EXPECT_NEAR(sc::length(sc::shading_normal(s, n, 5, 0.2, 0.3, 0.5)), 1.0, 1e-12);
  // The same from an unwelded copy (corners grouped by position).
  const sc::ShadingNormals u = sc::crease_normals(sphere(16, 32, false), 30);
  for (std::size_t t = 0; t < s.triangle_count(); ++t)
    for (std::size_t k = 0; k < 3; ++k) EXPECT_LT(sc::length(u.corners[t][k] - n.corners[t][k]), 1e-12);
  // Crease 0: flat.
  const sc::ShadingNormals flat = sc::crease_normals(s, 0);
  for (std::size_t t = 0; t < s.triangle_count(); ++t) {
    EXPECT_FALSE(flat.smooth[t]);
    EXPECT_EQ(sc::shading_normal(s, flat, static_cast<std::uint32_t>(t), 0.2, 0.3, 0.5).x, s.normal()[t].x);
  }
}

TEST(ShadingNormals, ACubeStaysFlatAtAnyCreaseBelowItsRightAngles) {
  // 12 triangles, faces at 90 degrees: every corner's neighbours within 89 degrees are
  // coplanar, so the faces shade with their own normals exactly; at 91 degrees they bend.
  sc::SceneDescription s_d;
  s_d.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  s_d.triangles = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                   {3, 6, 2}, {3, 7, 6}, {0, 4, 7}, {0, 7, 3}, {1, 2, 6}, {1, 6, 5}};
  s_d.materials = {{"white", sc::MaterialKind::Diffuse, {0.5, 0.5, 0.5}, {}}};
  s_d.triangle_material.assign(12, 0);
  sc::Scene s(std::move(s_d));
  const sc::ShadingNormals n = sc::crease_normals(s, 89);
  for (std::size_t t = 0; t < 12; ++t) EXPECT_FALSE(n.smooth[t]) << t;
  const sc::ShadingNormals bent = sc::crease_normals(s, 91);
  for (std::size_t t = 0; t < 12; ++t) EXPECT_TRUE(bent.smooth[t]) << t;
}

TEST(ShadingNormals, TheFilesNormalsWinWhereItGivesThem) {
  // normals.obj: a quad with a normal per corner, a triangle with one corner short of one
  // (crease normals there), a triangle wound against its normals (they are turned).
  const sc::Scene s = sc::load_scene(std::string(QMCRAD_FIXTURES) + "normals.obj").scene;
  const sc::ShadingNormals n = sc::crease_normals(s, 30);
  for (std::size_t t = 0; t < 2; ++t) {
    EXPECT_TRUE(n.smooth[t]);
    for (std::size_t k = 0; k < 3; ++k) {
      const sc::Vec3 want = s.corner_normals()[t][k];
      EXPECT_LT(sc::length(n.corners[t][k] - (1 / sc::length(want)) * want), 1e-15);
    }
  }
  EXPECT_FALSE(n.smooth[2]);  // its neighbour (triangle 3) is coplanar but faces the other way
  for (std::size_t k = 0; k < 3; ++k) EXPECT_GT(sc::dot(n.corners[3][k], s.normal()[3]), 0.9);
  // --flat: every triangle its face normal, file normals or not.
  const sc::ShadingNormals flat = sc::crease_normals(s, 0);
  for (std::size_t t = 0; t < 4; ++t) EXPECT_FALSE(flat.smooth[t]);
}
