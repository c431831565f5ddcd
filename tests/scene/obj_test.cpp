// Wavefront OBJ (io/obj.cpp): faces, groups and materials, polygons, normals, and every
// broken fixture named by file, line and value.

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "qmcrad/scene/import.hpp"
#include "qmcrad/scene/photometry.hpp"

#include "helpers.hpp"

namespace sc = qmcrad::scene;
using Kind = sc::SceneError::Kind;

using namespace qmcrad::scene::testing;

TEST(Obj, CubeWithMaterialsQuadsAndNegativeIndices) {
  const auto loaded = sc::load_scene(fixture("cube.obj"));
  const sc::Scene& s = loaded.scene;
  EXPECT_TRUE(loaded.warnings.empty()) << all(loaded.warnings);
  EXPECT_EQ(s.vertices().size(), 8u);
  EXPECT_EQ(s.triangle_count(), 12u);
  EXPECT_NEAR(s.total_area(), 6.0, 1e-12);
  ASSERT_EQ(s.materials().size(), 2u);
  // The last face uses negative indices -7 -3 -2 -6 = 2 6 7 3 (1-based): the x = 1 wall.
  const std::size_t last = 11;
  EXPECT_EQ(s.material_of(last).name, "red");
  EXPECT_DOUBLE_EQ(s.vertex(last, 0).x, 1.0);
  EXPECT_EQ(s.material_of(0).reflectance, (sc::Color{0.7, 0.7, 0.7}));
  // Inward: the floor (z = 0 face "1 2 3 4") has normal +z.
  EXPECT_DOUBLE_EQ(s.normal()[0].z, 1.0);
  ASSERT_EQ(s.cameras().size(), 1u);  // framed automatically, inside (the normals face inward)
  EXPECT_GT(s.cameras()[0].eye.z, 0.0);
  EXPECT_LT(s.cameras()[0].eye.z, 1.0);
  EXPECT_TRUE(s.lights().empty());
}

TEST(Obj, ConcavePolygonIsEarClipped) {
  const auto loaded = sc::load_scene(fixture("concave.obj"));
  const sc::Scene& s = loaded.scene;
  ASSERT_EQ(s.triangle_count(), 4u);
  EXPECT_NEAR(s.total_area(), 3.0, 1e-12);  // a fan from vertex 1 would cover 3.5 or overlap
  for (std::size_t t = 0; t < 4; ++t) {
    EXPECT_GT(s.area()[t], 0.0);
    EXPECT_DOUBLE_EQ(s.normal()[t].z, 1.0);  // winding kept
  }
  // Its face names normal 1 (f 1//1 ...), which the file does not have: that one warning.
  ASSERT_EQ(loaded.warnings.size(), 1u) << all(loaded.warnings);
  EXPECT_NE(loaded.warnings[0].str().find("6 face corner(s) name a normal the file does not have"), std::string::npos);
}

TEST(Obj, TextVariantsReadTheSame) {
  for (const char* name : {"forward_ref.obj", "continuation.obj", "crlf.obj", "utf8_bom.obj"}) {
    const auto loaded = sc::load_scene(fixture(name));
    EXPECT_EQ(loaded.scene.triangle_count(), 1u) << name;
    EXPECT_NEAR(loaded.scene.total_area(), 0.5, 1e-15) << name;
  }
}

TEST(Obj, BrokenFilesNameFileLineAndValue) {
  expect_error("bad_index.obj", Kind::Invalid, {"bad_index.obj:4:", "vertex index 4 out of range (3 vertices)"});
  expect_error("zero_index.obj", Kind::Invalid, {"zero_index.obj:4:", "vertex index 0"});
  expect_error("negative_index.obj", Kind::Invalid, {"negative_index.obj:3:", "-3", "before the first vertex"});
  expect_error("huge_index.obj", Kind::Invalid, {"huge_index.obj:4:", "99999999999999999999", "out of range"});
  expect_error("nan.obj", Kind::Invalid, {"nan.obj:2:", "'nan'", "not finite"});
  expect_error("inf.obj", Kind::Invalid, {"inf.obj:3:", "1e999"});
  expect_error("bad_number.obj", Kind::Invalid, {"bad_number.obj:2:", "'abc' is not a number"});
  expect_error("truncated.obj", Kind::Invalid, {"truncated.obj:3:", "vertex needs 3 coordinates, got 2"});
  expect_error("truncated_normal.obj", Kind::Invalid, {"truncated_normal.obj:4:", "normal needs 3 coordinates, got 2"});
  expect_error("empty.obj", Kind::Invalid, {"empty.obj", "no vertices and no faces"});
  expect_error("no_faces.obj", Kind::Invalid, {"no_faces.obj", "no faces (3 vertices)"});
  expect_error("utf16.obj", Kind::Unreadable, {"utf16.obj", "UTF-16"});
  expect_error("garbage.obj", Kind::Unreadable, {"garbage.obj", "NUL byte"});
  expect_error("negative_kd.obj", Kind::Invalid, {"neg.mtl:1:", "Kd is negative"});
  expect_error("nowhere.obj", Kind::Unreadable, {"nowhere.obj", "cannot open"});
  expect_error("cube.xyz", Kind::Unreadable, {"unknown mesh file type '.xyz'"});
}

TEST(Obj, VertexNormalsPerCorner) {
  const auto loaded = sc::load_scene(fixture("normals.obj"));
  const sc::Scene& s = loaded.scene;
  ASSERT_EQ(s.triangle_count(), 4u);
  ASSERT_EQ(s.corner_normals().size(), 4u);
  // The quad's two triangles: each corner the normal its vertex was given (unnormalised,
  // as in the file; negative indices count back from the last normal read).
  const std::array<sc::Vec3, 4> given{{{-0.1, 0, 1}, {0.1, 0, 1}, {0, 0.1, 2}, {0, -0.1, 1}}};
  for (std::size_t t = 0; t < 2; ++t)
    for (std::size_t k = 0; k < 3; ++k) {
      const sc::Vec3 n = s.corner_normals()[t][k], want = given[s.triangles()[t][k]];
      EXPECT_EQ(n.x, want.x);
      EXPECT_EQ(n.y, want.y);
      EXPECT_EQ(n.z, want.z);
    }
  // A normal the file does not have: a warning, computed normals for the face.
  const auto bad = sc::load_scene(fixture("bad_normal_index.obj"));
  ASSERT_EQ(bad.warnings.size(), 1u);
  EXPECT_NE(bad.warnings[0].str().find("normal index 2 out of range (1 normals) at line 5"), std::string::npos)
      << bad.warnings[0].str();
  EXPECT_EQ(sc::length(bad.scene.corner_normals()[0][0]), 0.0);
  // A corner without a normal: none for that triangle.
  EXPECT_EQ(sc::length(s.corner_normals()[2][0]) + sc::length(s.corner_normals()[2][1]) + sc::length(s.corner_normals()[2][2]),
            0.0);
  EXPECT_GT(sc::length(s.corner_normals()[3][0]), 0.0);
}

TEST(Obj, UsableProblemsAreWarnings) {
  const auto short_face = sc::load_scene(fixture("short_face.obj"));
  EXPECT_EQ(short_face.scene.triangle_count(), 1u);
  EXPECT_TRUE(has_warning(short_face.warnings, "short_face.obj:4: 1 face(s) with fewer than 3 vertices skipped"))
      << all(short_face.warnings);
  const auto missing_mtl = sc::load_scene(fixture("missing_mtl.obj"));
  EXPECT_TRUE(has_warning(missing_mtl.warnings, "missing_mtl.obj:1: material library 'nowhere.mtl' cannot be read"))
      << all(missing_mtl.warnings);
  EXPECT_EQ(missing_mtl.scene.material_of(0).reflectance, sc::default_material().reflectance);
  // A library named by a path that is not there, its file's name beside the OBJ: read,
  // with a warning that says so.
  const auto elsewhere = sc::load_scene(fixture("mtllib_elsewhere.obj"));
  EXPECT_TRUE(has_warning(elsewhere.warnings,
                          "mtllib_elsewhere.obj:2: material library 'scenes/check.mtl' is not there; read "
                          "'check.mtl' beside the OBJ instead"))
      << all(elsewhere.warnings);
  EXPECT_GT(elsewhere.scene.material_of(0).emission.r, 0);  // check.mtl's light
  const auto missing_material = sc::load_scene(fixture("missing_material.obj"));
  EXPECT_TRUE(
      has_warning(missing_material.warnings,
                  "missing_material.obj:5: material 'nosuch' is defined neither in a material library nor in a scene file"))
      << all(missing_material.warnings);
  const auto unknown = sc::load_scene(fixture("unknown_keyword.obj"));
  EXPECT_TRUE(has_warning(unknown.warnings, "unknown keywords ignored: 'frobnicate'")) << all(unknown.warnings);
  EXPECT_TRUE(has_warning(unknown.warnings, "1 line/point element(s) ignored")) << all(unknown.warnings);
}
