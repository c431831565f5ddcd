// glTF 2.0 import (tests/scene/fixtures/gltf/, written by make_fixtures.py there): every
// reading rule of read_gltf on features.gltf, the same scene from the .glb, and one broken
// file per fault, each named by its JSON pointer.

#include <gtest/gtest.h>

#include <cmath>

#include "helpers.hpp"
#include "qmcrad/scene/import.hpp"

namespace sc = qmcrad::scene;
using Kind = sc::SceneError::Kind;
using namespace qmcrad::scene::testing;

namespace {

// The quaternion of a quarter turn is written to 7 digits and its products leave ~1e-16:
// positions within 1e-6 (float storage), normals within 1e-6.
constexpr double kTol = 1e-6;

void expect_near(const sc::Vec3& a, const sc::Vec3& b, const std::string& what) {
  EXPECT_NEAR(a.x, b.x, kTol) << what;
  EXPECT_NEAR(a.y, b.y, kTol) << what;
  EXPECT_NEAR(a.z, b.z, kTol) << what;
}

}  // namespace

TEST(ImportGltf, EveryRuleOfTheReader) {
  const auto loaded = sc::load_scene(fixture("gltf/features.gltf"));
  const sc::Scene& s = loaded.scene;
  // 2 triangles + a strip of 2 + a fan of 2 + 3 single ones; the points are skipped.
  ASSERT_EQ(s.triangle_count(), 9u);
  // The child of a moved parent, turned a quarter about x: z = 0 becomes y = 2, +z -> -y.
  for (std::size_t t = 0; t < 2; ++t) {
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(s.vertex(t, k).y, 2, kTol);
    expect_near(s.normal[t], {0, -1, 0}, "turned triangle " + std::to_string(t));
    ASSERT_FALSE(s.corner_normals.empty());
    for (int k = 0; k < 3; ++k) expect_near(s.corner_normals[t][static_cast<std::size_t>(k)], {0, -1, 0}, "its NORMAL");
  }
  EXPECT_EQ(s.material_of(0).reflectance, (sc::Color{0.25, 0.5, 0.75}));
  EXPECT_NEAR(s.total_area, 2 * 0.5 + 2 * 0.5 + 2 * 2 + 3 * 0.5, 1e-9);
  // The strip under a mirroring node (scale -1 in x): the winding is turned, so the front
  // stays +z; emission is emissiveFactor x emissiveStrength.
  for (std::size_t t = 2; t < 4; ++t) {
    expect_near(s.normal[t], {0, 0, 1}, "mirrored strip triangle " + std::to_string(t));
    for (int k = 0; k < 3; ++k) EXPECT_LE(s.vertex(t, k).x, 0.0);
    EXPECT_EQ(s.material_of(t).emission, (sc::Color{8, 4, 2}));
  }
  ASSERT_EQ(s.lights.size(), 2u);
  // The fan under a matrix (x 2, moved 10 in x): a mirror of the base colour, 2 m^2 each.
  for (std::size_t t = 4; t < 6; ++t) {
    EXPECT_TRUE(s.material_of(t).mirror);
    EXPECT_EQ(s.material_of(t).reflectance, (sc::Color{0.9, 0.9, 0.8}));
    EXPECT_NEAR(s.area[t], 2, 1e-12);
    expect_near(s.normal[t], {0, 0, 1}, "fan");
    for (int k = 0; k < 3; ++k) EXPECT_GE(s.vertex(t, k).x, 10.0);
  }
  // glTF's defaults (base colour 1, metallic 1, roughness 1): diffuse 0.999, two warnings.
  EXPECT_FALSE(s.material_of(6).mirror);
  EXPECT_EQ(s.material_of(6).reflectance, (sc::Color{0.999, 0.999, 0.999}));
  EXPECT_TRUE(has_warning(loaded.warnings, "material 'defaults' (/materials/3): metallic 1, roughness 1 is not a mirror")) << all(loaded.warnings);
  EXPECT_TRUE(has_warning(loaded.warnings, "glTF's defaults are metallic 1, roughness 1")) << all(loaded.warnings);
  EXPECT_TRUE(has_warning(loaded.warnings, "base colour (1, 1, 1) >= 1 is clamped to 0.999")) << all(loaded.warnings);
  // No material: qmcrad's default grey. doubleSided: two-sided; the others are not.
  EXPECT_EQ(s.material_of(7).reflectance, sc::default_material().reflectance);
  ASSERT_EQ(s.two_sided.size(), 9u);
  for (std::size_t t = 0; t < 9; ++t) EXPECT_EQ(s.two_sided[t], t == 8 ? 1 : 0) << t;
  EXPECT_TRUE(has_warning(loaded.warnings, "KHR_materials_clearcoat is not modelled")) << all(loaded.warnings);
  EXPECT_TRUE(has_warning(loaded.warnings, "1 primitive(s) of points or lines are skipped (first: /meshes/2/primitives/1)"))
      << all(loaded.warnings);
  // The perspective camera, from its node: at (0, 0, 5) looking down -z, 45 degrees,
  // aspect 2 -> 512 x 256; the orthographic one is not read.
  ASSERT_EQ(s.cameras.size(), 1u);
  EXPECT_EQ(s.cameras[0].name, "front");
  expect_near(s.cameras[0].eye, {0, 0, 5}, "eye");
  expect_near(s.cameras[0].look_at, {0, 0, 4}, "look_at");
  expect_near(s.cameras[0].up, {0, 1, 0}, "up");
  EXPECT_NEAR(s.cameras[0].fov_y, 45, 1e-9);
  EXPECT_EQ(s.cameras[0].width, 512u);
  EXPECT_EQ(s.cameras[0].height, 256u);
  EXPECT_TRUE(has_warning(loaded.warnings, "/cameras/1: an orthographic camera is not read")) << all(loaded.warnings);
}

TEST(ImportGltf, BinaryAndTextAreTheSameScene) {
  const auto text = sc::load_scene(fixture("gltf/features.gltf"));
  const auto binary = sc::load_scene(fixture("gltf/features.glb"));
  EXPECT_EQ(text.scene.fingerprint(), binary.scene.fingerprint());
  EXPECT_EQ(text.warnings.size(), binary.warnings.size());
}

TEST(ImportGltf, OnlyPointsAndLinesIsNoScene) {
  // points_only.gltf reads the fan node alone, its primitives made points.
  expect_error("gltf/points_only.gltf", Kind::Invalid, {"points_only.gltf: no triangles in the file's scene"});
}

TEST(ImportGltf, BrokenFilesNameTheFault) {
  expect_error("gltf/bad_index.gltf", Kind::Invalid,
               {"bad_index.gltf: /accessors/2: index 9 (element 4) is out of range: the primitive has 4 vertices (/meshes/0/primitives/0)"});
  expect_error("gltf/cycle.gltf", Kind::Invalid, {"cycle.gltf: /nodes/", "its own ancestor"});
  expect_error("gltf/past_view.gltf", Kind::Invalid, {"past_view.gltf: /accessors/0: its 400 elements run past the end of bufferView 0"});
  expect_error("gltf/position_vec2.gltf", Kind::Invalid, {"/accessors/0: type VEC2 where VEC3 is needed", "POSITION"});
  expect_error("gltf/draco_required.gltf", Kind::Invalid, {"/extensionsRequired: the file requires KHR_draco_mesh_compression"});
  expect_error("gltf/missing_bin.gltf", Kind::Unreadable, {"missing_bin.gltf: not a readable glTF 2.0 file", "features_missing.bin"});
  expect_error("gltf/not_json.gltf", Kind::Unreadable, {"not_json.gltf: not a readable glTF 2.0 file", "parse error"});
  expect_error("gltf/truncated.glb", Kind::Unreadable, {"truncated.glb: not a readable glTF 2.0 file"});
  expect_error("gltf/nowhere.glb", Kind::Unreadable, {"nowhere.glb", "cannot open"});
}
