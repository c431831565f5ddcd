// The glTF binary export (io/gltf/export.cpp, export.hpp: GltfExport, write_glb, gltf_of):
// what it writes reads back as the same scene and lights, inconsistent input is refused,
// and its per-triangle arrays are accessors its extras name.

#include <cmath>
#include <cstring>
#include <string>

#include <gtest/gtest.h>

#include "qmcrad/scene/export.hpp"
#include "qmcrad/scene/import.hpp"
#include "qmcrad/scene/photometry.hpp"
#include "qmcrad/scene/surface.hpp"

#include "helpers.hpp"

namespace sc = qmcrad::scene;
using Kind = sc::SceneError::Kind;
using namespace qmcrad::scene::testing;

// The export writes the light sources back: read again, every kind is the same light (to
// the rounding of the node's quaternion and of the candela's Y).
TEST(ExportGltf, LightSourcesReadBackAsTheSameLights) {
  const sc::Scene s = sc::load_scene(fixture("lights/lights.toml")).scene;
  const std::string path = ::testing::TempDir() + "lights.glb";
  sc::write_glb(sc::gltf_of(s), path);
  const sc::Scene r = sc::load_scene(path).scene;
  ASSERT_EQ(r.light_sources().size(), s.light_sources().size());
  for (std::size_t k = 0; k < s.light_sources().size(); ++k) {
    const sc::Light &a = s.light_sources()[k], &b = r.light_sources()[k];
    EXPECT_EQ(a.kind, b.kind) << k;
    EXPECT_EQ(a.name, b.name) << k;
    if (a.kind != sc::Light::Kind::Directional) {
      EXPECT_NEAR(sc::length(a.position - b.position), 0, 1e-12) << k;
    }
    if (a.kind != sc::Light::Kind::Point) {
      EXPECT_NEAR(sc::length(a.direction - b.direction), 0, 1e-12) << k;
    }
    for (const auto& [x, y] : {std::pair{a.intensity, b.intensity}, std::pair{a.irradiance, b.irradiance}}) {
      EXPECT_NEAR(x.r, y.r, 1e-12 * (1 + x.r)) << k;
      EXPECT_NEAR(x.g, y.g, 1e-12 * (1 + x.g)) << k;
      EXPECT_NEAR(x.b, y.b, 1e-12 * (1 + x.b)) << k;
    }
    EXPECT_NEAR(a.inner_cone, b.inner_cone, 1e-15) << k;
    EXPECT_NEAR(a.outer_cone, b.outer_cone, 1e-15) << k;
  }
}

TEST(ExportGltf, AWrittenSceneReadsBackAsTheSameScene) {
  // Every data scene: the same triangles (positions to float), materials and sidedness.
  for (const char* name : {"cube", "cornell-box", "cornell-box-mirror", "office", "teapot-box", "living-room"}) {
    const sc::Scene s = sc::load_scene(std::string(QMCRAD_DATA) + "scenes/" + name + "/scene.toml").scene;
    const std::string path = ::testing::TempDir() + std::string(name) + ".glb";
    sc::write_glb(sc::gltf_of(s), path);
    const auto back = sc::load_scene(path);
    const sc::Scene& r = back.scene;
    ASSERT_EQ(r.triangle_count(), s.triangle_count()) << name;
    EXPECT_EQ(r.lights().size(), s.lights().size()) << name;
    for (std::size_t t = 0; t < s.triangle_count(); ++t) {
      const sc::Material &a = s.material_of(t), &b = r.material_of(t);
      ASSERT_EQ(a.reflectance, b.reflectance) << name << " triangle " << t;
      ASSERT_EQ(a.emission, b.emission) << name << " triangle " << t;
      ASSERT_EQ(a.kind, b.kind) << name << " triangle " << t;
      ASSERT_EQ(a.name, b.name) << name << " triangle " << t;
      // Positions are floats in glTF: within half a float ulp of the scene's size.
      for (int k = 0; k < 3; ++k) {
        const sc::Vec3 d = s.vertex(t, k) - r.vertex(t, k);
        ASSERT_LE(sc::length(d), 1e-7 * s.bounds().diagonal()) << name << " triangle " << t;
      }
    }
    EXPECT_EQ(r.two_sided(), s.two_sided()) << name;
    ASSERT_EQ(r.cameras().size(), s.cameras().size()) << name;
    for (std::size_t c = 0; c < s.cameras().size(); ++c) {
      EXPECT_EQ(r.cameras()[c].name, s.cameras()[c].name);
      EXPECT_NEAR(r.cameras()[c].fov_y, s.cameras()[c].fov_y, 1e-9);
      expect_near(r.cameras()[c].eye, s.cameras()[c].eye, "eye");
      const sc::Vec3 f = s.cameras()[c].look_at - s.cameras()[c].eye, g = r.cameras()[c].look_at - r.cameras()[c].eye;
      expect_near((1 / sc::length(g)) * g, (1 / sc::length(f)) * f, "view direction");
      // The same image: glTF's up is the scene file's made orthogonal to the view.
      const sc::Vec3 right = sc::cross(f, s.cameras()[c].up), up = sc::cross(right, f);
      expect_near(r.cameras()[c].up, (1 / sc::length(up)) * up, "up");
      EXPECT_EQ(r.cameras()[c].width, s.cameras()[c].width);
      EXPECT_EQ(r.cameras()[c].height, s.cameras()[c].height);
    }
    for (const auto& w : back.warnings)  // a written file is clean: no defaults, no extensions
      ADD_FAILURE() << name << ": " << w.str();
  }
  // The cube's coordinates are floats: bitwise the same scene.
  const sc::Scene cube = sc::load_scene(std::string(QMCRAD_DATA) + "scenes/" + "cube/scene.toml").scene;
  sc::write_glb(sc::gltf_of(cube), ::testing::TempDir() + "cube-again.glb");
  EXPECT_EQ(sc::load_scene(::testing::TempDir() + "cube-again.glb").scene.fingerprint(), cube.fingerprint());
}

TEST(ExportGltf, InconsistentInputIsRefused) {
  sc::GltfExport e;
  e.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  e.triangles = {{0, 1, 2}};
  e.materials = {sc::default_material()};
  EXPECT_NO_THROW(sc::glb_bytes(e));
  e.vertex_colors = {{0, 0, 0}, {1, 1, 1}, {1.5, 0, 0}};
  EXPECT_THROW(sc::glb_bytes(e), std::invalid_argument);  // COLOR_0 above 1
  e.vertex_colors.clear();
  e.vertex_attributes = {{"RADIANCE", {{0, 0, 0}, {1, 1, 1}, {2, 0, 0}}}};
  EXPECT_THROW(sc::glb_bytes(e), std::invalid_argument);  // not named _...
  e.vertex_attributes = {{"_RADIANCE", {{0, 0, 0}}}};
  EXPECT_THROW(sc::glb_bytes(e), std::invalid_argument);  // not one per position
  e.vertex_attributes.clear();
  e.extras = "[1, 2]";
  EXPECT_THROW(sc::glb_bytes(e), std::invalid_argument);  // not an object
  e.extras.clear();
  e.triangles = {{0, 1, 3}};
  EXPECT_THROW(sc::glb_bytes(e), std::invalid_argument);  // index out of range
  e.triangles = {{0, 1, 2}};
  e.triangle_arrays = {{"radiance", 3, false, {1, 2}}};
  EXPECT_THROW(sc::glb_bytes(e), std::invalid_argument);  // not 3 values per triangle
  e.triangle_arrays = {{"element", 1, true, {0.5}}};
  EXPECT_THROW(sc::glb_bytes(e), std::invalid_argument);  // not an integer
}

TEST(ExportGltf, TriangleArraysAreAccessorsNamedInTheExtras) {
  sc::GltfExport e;
  e.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  e.triangles = {{0, 1, 2}, {1, 3, 2}};
  e.materials = {sc::default_material()};
  e.extras = R"({"qmcrad": {"format": 1}})";
  e.triangle_arrays = {{"element", 1, true, {7, 9}}, {"radiance", 3, false, {0.5, 0.25, 0.125, 1, 2, 4}}};
  const std::vector<unsigned char> glb = sc::glb_bytes(e);
  // The JSON chunk: after the 12-byte header, its length and type.
  std::uint32_t length = 0;
  std::memcpy(&length, glb.data() + 12, 4);
  const std::string json(reinterpret_cast<const char*>(glb.data()) + 20, length);
  EXPECT_NE(json.find(R"("qmcrad":{"arrays":{"element":)"), std::string::npos) << json;
  EXPECT_NE(json.find(R"("format":1)"), std::string::npos) << json;
  EXPECT_NE(json.find(R"("componentType":5125,"count":2,"name":"element","type":"SCALAR")"), std::string::npos) << json;
  EXPECT_NE(json.find(R"("componentType":5126,"count":2,"name":"radiance","type":"VEC3")"), std::string::npos) << json;
  // And it is a glTF file qmcrad reads back (the arrays are extra data, not geometry).
  const std::string path = ::testing::TempDir() + "arrays.glb";
  sc::write_glb(e, path);
  EXPECT_EQ(sc::load_scene(path).scene.triangle_count(), 2u);
}

// A pane written to glTF (KHR_materials_transmission and _ior) and to OBJ + MTL (Tf, Ni,
// illum 4) reads back as the same pane: the writers invert the readers' tint rule, to
// rounding (the MTL's numbers are printed to 17 digits, the glTF's as JSON doubles).
TEST(ExportGltf, APaneReadsBackAsTheSamePane) {
  sc::SceneDescription d;
  d.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  d.triangles = {{0, 1, 2}};
  sc::Material glass{"pane", sc::MaterialKind::Glass, {}, {}};
  glass.transmittance = {0.8, 0.85, 0.7};
  glass.ior = 1.47;
  d.materials = {glass};
  d.triangle_material = {0};
  const sc::Scene s(std::move(d));
  const std::string glb = ::testing::TempDir() + "pane.glb", obj = ::testing::TempDir() + "pane.obj";
  sc::write_glb(sc::gltf_of(s), glb);
  sc::write_mesh(s, obj);
  for (const std::string& path : {glb, obj}) {
    const auto back = sc::load_scene(path);
    const sc::Material& m = back.scene.material_of(0);
    ASSERT_TRUE(m.is_glass()) << path;
    EXPECT_NEAR(m.ior, 1.47, 1e-15) << path;
    EXPECT_NEAR(m.transmittance.r, 0.8, 1e-12) << path;
    EXPECT_NEAR(m.transmittance.g, 0.85, 1e-12) << path;
    EXPECT_NEAR(m.transmittance.b, 0.7, 1e-12) << path;
    EXPECT_TRUE(back.scene.is_two_sided(0)) << path;
  }
}
