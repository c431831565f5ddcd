// glTF 2.0 import (tests/scene/fixtures/gltf/, written by make_fixtures.py there): every
// reading rule of read_gltf on features.gltf, the same scene from the .glb, and one broken
// file per fault, each named by its JSON pointer.

#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

#include "qmcrad/scene/export.hpp"
#include "qmcrad/scene/import.hpp"
#include "qmcrad/scene/photometric.hpp"
#include "qmcrad/scene/photometry.hpp"
#include "qmcrad/scene/surface.hpp"

#include "helpers.hpp"

namespace sc = qmcrad::scene;
using Kind = sc::SceneError::Kind;
using namespace qmcrad::scene::testing;

namespace {

// Positions go through floats: within 1e-6 (expect_near's tolerance too).
constexpr double kTol = 1e-6;

}  // namespace

TEST(ImportGltf, EveryRuleOfTheReader) {
  const auto loaded = sc::load_scene(fixture("gltf/features.gltf"));
  const sc::Scene& s = loaded.scene;
  // 2 triangles + a strip of 2 + a fan of 2 + 3 single ones; the points are skipped.
  ASSERT_EQ(s.triangle_count(), 9u);
  // The child of a moved parent, turned a quarter about x: z = 0 becomes y = 2, +z -> -y.
  for (std::size_t t = 0; t < 2; ++t) {
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(s.vertex(t, k).y, 2, kTol);
    expect_near(s.normal()[t], {0, -1, 0}, "turned triangle " + std::to_string(t));
    ASSERT_FALSE(s.corner_normals().empty());
    for (int k = 0; k < 3; ++k) expect_near(s.corner_normals()[t][static_cast<std::size_t>(k)], {0, -1, 0}, "its NORMAL");
  }
  EXPECT_EQ(s.material_of(0).reflectance, (sc::Color{0.25, 0.5, 0.75}));
  EXPECT_NEAR(s.total_area(), 2 * 0.5 + 2 * 0.5 + 2 * 2 + 3 * 0.5, 1e-9);
  // The strip under a mirroring node (scale -1 in x): the winding is turned, so the front
  // stays +z; emission is emissiveFactor x emissiveStrength.
  for (std::size_t t = 2; t < 4; ++t) {
    expect_near(s.normal()[t], {0, 0, 1}, "mirrored strip triangle " + std::to_string(t));
    for (int k = 0; k < 3; ++k) EXPECT_LE(s.vertex(t, k).x, 0.0);
    EXPECT_EQ(s.material_of(t).emission, (sc::Color{8, 4, 2}));
  }
  ASSERT_EQ(s.lights().size(), 2u);
  // The fan under a matrix (x 2, moved 10 in x): a mirror of the base colour, 2 m^2 each.
  for (std::size_t t = 4; t < 6; ++t) {
    EXPECT_TRUE(s.material_of(t).is_mirror());
    EXPECT_EQ(s.material_of(t).reflectance, (sc::Color{0.9, 0.9, 0.8}));
    EXPECT_NEAR(s.area()[t], 2, 1e-12);
    expect_near(s.normal()[t], {0, 0, 1}, "fan");
    for (int k = 0; k < 3; ++k) EXPECT_GE(s.vertex(t, k).x, 10.0);
  }
  // glTF's defaults (base colour 1, metallic 1, roughness 1): diffuse 0.999, two warnings.
  EXPECT_FALSE(s.material_of(6).is_mirror());
  EXPECT_EQ(s.material_of(6).reflectance, (sc::Color{0.999, 0.999, 0.999}));
  EXPECT_TRUE(has_warning(loaded.warnings, "material 'defaults' (/materials/3): metallic 1, roughness 1 is not a mirror"))
      << all(loaded.warnings);
  EXPECT_TRUE(has_warning(loaded.warnings, "glTF's defaults are metallic 1, roughness 1")) << all(loaded.warnings);
  EXPECT_TRUE(has_warning(loaded.warnings, "base colour (1, 1, 1) >= 1 is clamped to 0.999")) << all(loaded.warnings);
  // No material: qmcrad's default grey. doubleSided: two-sided; the others are not.
  EXPECT_EQ(s.material_of(7).reflectance, sc::default_material().reflectance);
  ASSERT_EQ(s.two_sided().size(), 9u);
  for (std::size_t t = 0; t < 9; ++t) EXPECT_EQ(s.two_sided()[t], t == 8 ? 1 : 0) << t;
  EXPECT_TRUE(has_warning(loaded.warnings, "KHR_materials_clearcoat is not modelled")) << all(loaded.warnings);
  EXPECT_TRUE(has_warning(loaded.warnings, "1 primitive(s) of points or lines are skipped (first: /meshes/2/primitives/1)"))
      << all(loaded.warnings);
  // The perspective camera, from its node: at (0, 0, 5) looking down -z, 45 degrees,
  // aspect 2 -> 512 x 256; the orthographic one is not read.
  ASSERT_EQ(s.cameras().size(), 1u);
  EXPECT_EQ(s.cameras()[0].name, "front");
  expect_near(s.cameras()[0].eye, {0, 0, 5}, "eye");
  expect_near(s.cameras()[0].look_at, {0, 0, 4}, "look_at");
  expect_near(s.cameras()[0].up, {0, 1, 0}, "up");
  EXPECT_NEAR(s.cameras()[0].fov_y, 45, 1e-9);
  EXPECT_EQ(s.cameras()[0].width, 512u);
  EXPECT_EQ(s.cameras()[0].height, 256u);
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

TEST(ImportGltf, DracoCompressedMeshesAreDecoded) {
  // draco_quad.gltf: a 2 x 1 m quad as draco_encoder compresses it (positions quantised to
  // 11 bits over the 2 m range: a step of 2 / 2047 m).
  const auto loaded = sc::load_scene(fixture("gltf/draco_quad.gltf"));
  const sc::Scene& s = loaded.scene;
  ASSERT_EQ(s.triangle_count(), 2u);
  const double step = 2.0 / 2047;
  for (const sc::Vec3& v : s.vertices()) {
    const bool corner = (std::abs(v.x) < step || std::abs(v.x - 2) < step) && (std::abs(v.y) < step || std::abs(v.y - 1) < step);
    EXPECT_TRUE(corner && std::abs(v.z) < step) << v.x << " " << v.y << " " << v.z;
  }
  EXPECT_NEAR(s.total_area(), 2.0, 4 * step);
}

// EXT_meshopt_compression as gltfpack 0.18 writes it (make_meshopt.sh): lit_room.gltf
// compressed, with and without a fallback buffer (whose file is absent: it is never read),
// reads as the room: its 12 triangles within the 14-bit quantisation of positions (a step
// of 4 / 16383 m over its 4 m extent), its two lights where they were. features.gltf
// compressed more (-cc: normals octahedral-filtered) keeps its triangles' area.
TEST(ImportGltf, MeshoptCompressedFilesAreDecoded) {
  const sc::Scene room = sc::load_scene(fixture("gltf/lit_room.gltf")).scene;
  for (const char* name : {"gltf/meshopt_room.glb", "gltf/meshopt_fallback.gltf"}) {
    SCOPED_TRACE(name);
    const sc::Scene s = sc::load_scene(fixture(name)).scene;
    ASSERT_EQ(s.triangle_count(), room.triangle_count());
    const double step = 4.0 / 16383;
    EXPECT_NEAR(s.total_area(), room.total_area(), 4 * step * 59);
    EXPECT_LE(sc::length(s.bounds().lo - room.bounds().lo), 2 * step);
    EXPECT_LE(sc::length(s.bounds().hi - room.bounds().hi), 2 * step);
    ASSERT_EQ(s.light_sources().size(), 2u);
    for (std::size_t l = 0; l < 2; ++l)
      EXPECT_NEAR(sc::length(s.light_sources()[l].position - room.light_sources()[l].position), 0, 1e-6) << l;
  }
  const sc::Scene features = sc::load_scene(fixture("gltf/features.gltf")).scene;
  const sc::Scene packed = sc::load_scene(fixture("gltf/meshopt_features.glb")).scene;
  EXPECT_EQ(packed.triangle_count(), features.triangle_count());
  EXPECT_NEAR(packed.total_area() / features.total_area(), 1, 1e-3);
}

// A buffer whose file holds 20 bytes more than its byteLength (as three glTF light test
// scenes' do) reads its first byteLength bytes, and says so; one that holds fewer is refused.
TEST(ImportGltf, ABufferLongerThanDeclaredIsReadToItsLength) {
  const auto loaded = sc::load_scene(fixture("gltf/long_buffer.gltf"));
  EXPECT_EQ(loaded.scene.triangle_count(), sc::load_scene(fixture("gltf/features.gltf")).scene.triangle_count());
  EXPECT_TRUE(
      has_warning(loaded.warnings, "/buffers/0: its file 'long_buffer.bin' holds 216 bytes, 20 more than its byteLength 196"));
  // A repository's Git LFS pointers in place of its files are named as such.
  expect_error("gltf/lfs_buffer.gltf", Kind::Invalid, {"/buffers/0: its file 'lfs_buffer.bin' is a Git LFS pointer"});
  expect_error("gltf/lfs_pointer.gltf", Kind::Unreadable, {"lfs_pointer.gltf: the file is a Git LFS pointer"});
  expect_error("gltf/short_buffer.gltf", Kind::Invalid,
               {"short_buffer.gltf: /buffers/0: its file 'short_buffer.bin' holds 188 bytes, fewer than its byteLength 196"});
}

TEST(ImportGltf, BrokenFilesNameTheFault) {
  expect_error("gltf/bad_index.gltf", Kind::Invalid,
               {"bad_index.gltf: /accessors/2: index 9 (element 4) is out of range: the primitive has 4 vertices "
                "(/meshes/0/primitives/0)"});
  expect_error("gltf/cycle.gltf", Kind::Invalid, {"cycle.gltf: /nodes/", "its own ancestor"});
  expect_error("gltf/past_view.gltf", Kind::Invalid,
               {"past_view.gltf: /accessors/0: its 400 elements run past the end of bufferView 0"});
  expect_error("gltf/position_vec2.gltf", Kind::Invalid, {"/accessors/0: type VEC2 where VEC3 is needed", "POSITION"});
  // meshopt data that does not decode (its codec's header byte broken), and a buffer view
  // in a fallback buffer, which holds no data, that is not compressed.
  expect_error("gltf/meshopt_corrupt.glb", Kind::Invalid,
               {"meshopt_corrupt.glb: /bufferViews/0/extensions/EXT_meshopt_compression: meshoptimizer 0.18 cannot decode it"});
  expect_error("gltf/meshopt_fallback_view.gltf", Kind::Invalid,
               {"/bufferViews/0: it lies in buffer 1, a meshopt fallback that holds no data"});
  // Draco data that does not decode to what the primitive names.
  expect_error("gltf/draco_corrupt.gltf", Kind::Invalid,
               {"draco_corrupt.gltf: /meshes/0/primitives/0/extensions/KHR_draco_mesh_compression"});
  // A field of the wrong JSON type where the decoders read it (the fuzzer found it escaping).
  expect_error("gltf/draco_string_view.gltf", Kind::Invalid,
               {"draco_string_view.gltf: /meshes/0/primitives/0/extensions/KHR_draco_mesh_compression/bufferView: '\"0\"' "
                "is not a whole number"});
  expect_error("gltf/draco_meshes_object.gltf", Kind::Invalid,
               {"draco_meshes_object.gltf: a buffer, buffer view or compressed primitive has a field of the wrong type"});
  expect_error("gltf/draco_float_offset.gltf", Kind::Invalid,
               {"draco_float_offset.gltf: /bufferViews/0/byteOffset: '1e+30' is not a whole number"});
  expect_error("gltf/missing_bin.gltf", Kind::Unreadable,
               {"missing_bin.gltf: /buffers/0: its file 'features_missing.bin' is not there"});
  expect_error("gltf/not_json.gltf", Kind::Unreadable, {"not_json.gltf: not a readable glTF 2.0 file", "parse error"});
  expect_error("gltf/truncated.glb", Kind::Unreadable, {"truncated.glb: not a readable glTF 2.0 file"});
  expect_error("gltf/nowhere.glb", Kind::Unreadable, {"nowhere.glb", "cannot open"});
}

// Sparse accessors (glTF 3.6.2.3): a substitution over a buffer view, and one over zeros.
TEST(ImportGltf, SparseAccessorsSubstituteTheirElements) {
  const auto loaded = sc::load_scene(fixture("gltf/sparse.gltf"));
  const sc::Scene& s = loaded.scene;
  ASSERT_EQ(s.triangle_count(), 3u);
  expect_near(s.vertex(0, 2), {1.5, 1.5, 0}, "the quad's substituted corner");
  expect_near(s.vertex(1, 1), {1.5, 1.5, 0}, "the quad's substituted corner, second triangle");
  expect_near(s.vertex(0, 1), {1, 0, 0}, "a corner left as the view has it");
  expect_near(s.vertex(2, 0), {0, 0, 1}, "the triangle over zeros");
  expect_near(s.vertex(2, 1), {1, 0, 1}, "the triangle over zeros");
  expect_near(s.vertex(2, 2), {0, 1, 1}, "the triangle over zeros");
  EXPECT_NEAR(s.total_area(), 2.0, kTol);
}

// KHR_mesh_quantization: normalized SHORT positions (32767 -> 1) scaled by their node, BYTE
// normals (127 -> 1), plain UNSIGNED_BYTE positions scaled by 0.1. Normalized shorts are
// exact at 0 and 32767; the 0.1 scale is a float: 1e-6.
TEST(ImportGltf, QuantizedMeshesAreDequantisedByTheirNodes) {
  const auto loaded = sc::load_scene(fixture("gltf/quantized.gltf"));
  const sc::Scene& s = loaded.scene;
  ASSERT_EQ(s.triangle_count(), 3u);
  expect_near(s.vertex(0, 1), {2, 0, 0}, "a normalized SHORT corner scaled by 2");
  expect_near(s.vertex(0, 2), {2, 2, 0}, "a normalized SHORT corner scaled by 2");
  expect_near(s.vertex(2, 1), {1, 0, 1}, "an UNSIGNED_BYTE corner scaled by 0.1, moved up 1");
  expect_near(s.vertex(2, 2), {0, 1, 1}, "an UNSIGNED_BYTE corner scaled by 0.1, moved up 1");
  expect_near(s.normal()[0], {0, 0, 1}, "the quad's face normal");
  EXPECT_NEAR(s.total_area(), 4.5, kTol);
}

TEST(ImportGltf, BrokenSparseAndQuantizedFilesNameTheFault) {
  expect_error(
      "gltf/quantized_undeclared.gltf", Kind::Invalid,
      {"/accessors/0: componentType 5122 (SHORT) where FLOAT (5126) is needed", "KHR_mesh_quantization", "does not declare"});
  expect_error("gltf/quantized_normal_raw.gltf", Kind::Invalid,
               {"/accessors/1: componentType 5120 (BYTE), not normalized,", "NORMAL", "normalized BYTE or SHORT normals"});
  expect_error("gltf/sparse_unordered.gltf", Kind::Invalid,
               {"/accessors/0/sparse/indices: index 1 (at 1) does not increase on the one before it"});
  expect_error("gltf/sparse_past_count.gltf", Kind::Invalid,
               {"/accessors/0/sparse/indices: index 7 (at 0) is not below the accessor's count 4"});
  expect_error("gltf/sparse_short_values.gltf", Kind::Invalid,
               {"/accessors/0/sparse/values: its 1 values run past the end of bufferView"});
}

// KHR_lights_punctual as Blender 3.4 writes it (make_fixtures.py, lit_room): the lights
// are read in candela with their colour's hue, placed by their nodes, shining down -z.
TEST(ImportGltf, PunctualLightsAsBlenderWritesThem) {
  const auto loaded = sc::load_scene(fixture("gltf/lit_room.gltf"));
  const sc::Scene& s = loaded.scene;
  EXPECT_TRUE(s.lights().empty());
  ASSERT_EQ(s.light_sources().size(), 2u);
  const sc::Light &lamp = s.light_sources()[0], &spot = s.light_sources()[1];
  EXPECT_EQ(lamp.kind, sc::Light::Kind::Point);
  EXPECT_EQ(lamp.name, "Lamp");
  EXPECT_NEAR(lamp.position.x, 2, 1e-12);
  EXPECT_NEAR(lamp.position.y, 2, 1e-12);
  EXPECT_NEAR(lamp.position.z, 1.5, 1e-12);
  EXPECT_NEAR(sc::kLuminousEfficacy * sc::luma(lamp.intensity), 100, 1e-9);
  EXPECT_EQ(spot.kind, sc::Light::Kind::Spot);
  EXPECT_NEAR(spot.direction.y, -1, 1e-7);  // a quarter turn about x takes -z to -y (7 digits: the file's)
  EXPECT_NEAR(spot.inner_cone, 0.3, 1e-15);
  EXPECT_NEAR(spot.outer_cone, 0.6, 1e-15);
  EXPECT_NEAR(sc::kLuminousEfficacy * sc::luma(spot.intensity), 500, 1e-9);
  EXPECT_NEAR(spot.intensity.b / spot.intensity.r, 0.8, 1e-12);
  EXPECT_TRUE(has_warning(loaded.warnings, "light 'Spot': range is ignored"));
  EXPECT_TRUE(has_warning(loaded.warnings, "made by Blender, whose exporter drops area lights"));
}

// EXT_lights_ies (make_fixtures.py, ies_room): profiles by uri, in a buffer view and in a
// data URI, each read as the IES file it holds; placed and aimed by their nodes (-z the
// nadir or aim, +x C = 0 or the measured up), the candela times the multiplier and, per
// channel, the colour.
TEST(ImportGltf, IesLightsAreLuminairesOfTheirProfiles) {
  const auto loaded = sc::load_scene(fixture("gltf/ies_room.gltf"));
  const sc::Scene& s = loaded.scene;
  ASSERT_EQ(s.light_sources().size(), 3u);
  const std::string files = fixture("photometric/files/");
  const char* tables[] = {"full.ies", "one.ies", "type_b.ies"};
  for (std::size_t k = 0; k < 3; ++k) {
    const sc::Light& l = s.light_sources()[k];
    EXPECT_EQ(l.kind, sc::Light::Kind::Goniometric) << k;
    const sc::PhotometricTable t = sc::read_ies(files + tables[k]);
    EXPECT_EQ(l.table->candela, t.candela) << k;
    EXPECT_EQ(l.table->system, t.system) << k;
    EXPECT_NEAR(l.c0.x, 1, 1e-7) << k;  // the file's quaternion has 7 digits
  }
  const sc::Light &down = s.light_sources()[0], &embedded = s.light_sources()[1], &flood = s.light_sources()[2];
  EXPECT_EQ(down.name, "downlight");
  EXPECT_NEAR(down.position.y, 2.4, 1e-12);
  EXPECT_NEAR(down.direction.y, -1, 1e-7);
  EXPECT_NEAR(sc::kLuminousEfficacy * sc::luma(down.intensity), 1, 1e-12);
  EXPECT_NEAR(sc::kLuminousEfficacy * embedded.intensity.r, 2, 1e-12);
  EXPECT_NEAR(embedded.intensity.g / embedded.intensity.r, 0.5, 1e-12);
  EXPECT_NEAR(embedded.intensity.b / embedded.intensity.r, 0.25, 1e-12);
  EXPECT_NEAR(flood.direction.z, -1, 1e-12);
  EXPECT_TRUE(loaded.warnings.empty()) << loaded.warnings.front().message;
  expect_error("gltf/ies_missing.gltf", Kind::Unreadable,
               {"ies_missing.gltf: /extensions/EXT_lights_ies/lights/0/uri: the IES file 'nowhere.ies' is not there"});
  expect_error("gltf/ies_bad_light.gltf", Kind::Invalid, {"/extensions/EXT_lights_ies: light profile 5 does not exist"});
  // Indices past any int are refused as such, not cast (the fuzzer found the cast).
  expect_error("gltf/ies_huge_light.gltf", Kind::Invalid, {"/extensions/EXT_lights_ies: its light 1e+30 is not an index"});
  expect_error("gltf/ies_huge_view.gltf", Kind::Invalid,
               {"/extensions/EXT_lights_ies/lights/1/bufferView: buffer view 1e+30 does not exist"});
}

TEST(ImportGltf, BlendersExportOfTheCornellBox) {
  // blender/cornell-box-blender.glb: Blender 3.4's glTF export (make_cornell_box.py there)
  // of data/scenes/cornell-box. Its values went through Blender's floats: 1e-6.
  const auto loaded = sc::load_scene(fixture("gltf/blender/cornell-box-blender.glb"));
  const sc::Scene& s = loaded.scene;
  const auto obj = sc::load_scene(std::string(QMCRAD_DATA) + "scenes/cornell-box/scene.toml");
  ASSERT_EQ(s.triangle_count(), obj.scene.triangle_count());
  EXPECT_NEAR(s.total_area(), obj.scene.total_area(), 1e-6);
  auto find = [](const sc::Scene& sc_, const std::string& name) -> const sc::Material& {
    for (const sc::Material& m : sc_.materials())
      if (m.name == name) return m;
    throw std::runtime_error("no material " + name);
  };
  for (const char* name : {"white", "red", "green", "light"}) {
    const sc::Material &a = find(s, name), &b = find(obj.scene, name);
    EXPECT_NEAR(a.reflectance.r, b.reflectance.r, 1e-6) << name;
    EXPECT_NEAR(a.reflectance.g, b.reflectance.g, 1e-6) << name;
    EXPECT_NEAR(a.reflectance.b, b.reflectance.b, 1e-6) << name;
    EXPECT_NEAR(a.emission.r, b.emission.r, 1e-5) << name;  // 17 x a float factor
    EXPECT_NEAR(a.emission.g, b.emission.g, 1e-5) << name;
    EXPECT_NEAR(a.emission.b, b.emission.b, 1e-5) << name;
    EXPECT_FALSE(a.is_mirror()) << name;
  }
  ASSERT_EQ(s.lights().size(), 2u);
  // Blender writes doubleSided for every material; the lamp's warning says what to do.
  for (std::uint8_t t : s.two_sided()) EXPECT_EQ(t, 1);
  EXPECT_TRUE(has_warning(loaded.warnings, "'light' (/materials/3) emits and is doubleSided")) << all(loaded.warnings);
  EXPECT_FALSE(has_warning(loaded.warnings, "KHR_materials_specular")) << all(loaded.warnings);
  // Its camera is the scene file's, through Blender's Z-up frame and back.
  ASSERT_EQ(s.cameras().size(), 1u);
  const sc::Camera &c = s.cameras()[0], &want = obj.scene.cameras()[0];
  expect_near(c.eye, want.eye, "eye");
  EXPECT_NEAR(c.fov_y, want.fov_y, 1e-5);
  const sc::Vec3 f = c.look_at - c.eye;
  expect_near((1 / sc::length(f)) * f, {0, 0, 1}, "view direction");
  // two_sided = false in a scene file makes it one-sided, as the OBJ is.
  const auto one = sc::load_scene(fixture("gltf/blender/one-sided.toml"));
  for (std::uint8_t t : one.scene.two_sided()) EXPECT_EQ(t, 0);
}

TEST(ImportGltf, ABaseColourTextureMultipliesTheFactorAtEachPoint) {
  // textured.gltf: a unit quad, a 2 x 2 sRGB texture (red, green above; blue, white below)
  // sampled NEAREST, times baseColorFactor (0.8, 0.6, 0.4). Triangle 0 is (0,0) (1,0) (1,1),
  // triangle 1 (0,0) (1,1) (0,1); a point at barycentric weights (b1, b2) of vertices 1, 2.
  const auto loaded = sc::load_scene(fixture("gltf/textured.gltf"));
  const sc::Scene& s = loaded.scene;
  ASSERT_TRUE(s.material_of(0).reflectance_map.has_value());
  ASSERT_EQ(s.textures().size(), 1u);
  EXPECT_EQ(s.textures()[0].filter, sc::Texture::Filter::Nearest);
  auto near = [](sc::Color a, sc::Color b) { return std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b) < 1e-12; };
  // (0.75, 0.25): bottom right, white (held at 0.999 nowhere: the factor is below it).
  EXPECT_TRUE(near(s.reflectance_at(0, 0.5, 0.25), {0.8, 0.6, 0.4}));
  // (0.75, 0.75): top right, green. (0.25, 0.75): top left, red. (0.25, 0.25): blue.
  EXPECT_TRUE(near(s.reflectance_at(0, 0.0, 0.75), {0, 0.6, 0}));
  EXPECT_TRUE(near(s.reflectance_at(1, 0.25, 0.5), {0.8, 0, 0}));
  EXPECT_TRUE(near(s.reflectance_at(1, 0.25, 0.0), {0, 0, 0.4}));
  // The area mean over the quad: the texture's linear mean 0.5 times the factor. Each
  // triangle holds half of two texels and all of one: (white + green/2 + blue/2) / 2 and
  // (red + green/2 + blue/2) / 2 of the texels' sum over 4, to the lattice's resolution.
  const sc::Scene::Corners whole{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  const sc::Color m0 = s.mean_reflectance(0, whole), m1 = s.mean_reflectance(1, whole);
  EXPECT_NEAR(0.5 * (m0.r + m1.r), 0.4, 0.02);
  EXPECT_NEAR(0.5 * (m0.g + m1.g), 0.3, 0.02);
  EXPECT_NEAR(m0.r, 0.8 * 0.5, 0.02);   // white's 1 of 2
  EXPECT_NEAR(m1.g, 0.6 * 0.25, 0.02);  // half of green
  EXPECT_FALSE(has_warning(loaded.warnings, "baseColorTexture")) << all(loaded.warnings);
}

// KHR_materials_transmission: a pane of index KHR_materials_ior's, its normal transmittance
// the factor times the base colour times a lossless pane's; the volume's thickness said.
TEST(ImportGltf, TransmissionIsAPane) {
  const auto loaded = sc::load_scene(fixture("gltf/glazed.gltf"));
  const sc::Scene& s = loaded.scene;
  ASSERT_EQ(s.triangle_count(), 4u);
  const sc::Material& w = s.material_of(0);
  ASSERT_TRUE(w.is_glass());
  EXPECT_EQ(w.ior, 1.45);
  const double lim = sc::pane_limit(1.45);
  EXPECT_NEAR(w.transmittance.r, 0.9 * 0.9 * lim, 1e-15);
  EXPECT_NEAR(w.transmittance.b, 0.9 * 1.0 * lim, 1e-15);
  EXPECT_TRUE(s.material_of(2).diffuse());  // a factor of 0
  EXPECT_TRUE(has_warning(loaded.warnings, "KHR_materials_volume's thickness is not modelled")) << all(loaded.warnings);
  EXPECT_FALSE(has_warning(loaded.warnings, "KHR_materials_transmission is not modelled")) << all(loaded.warnings);
  expect_error("gltf/transmission_above_one.gltf", Kind::Invalid, {"transmissionFactor 1.500000 is not in [0, 1]"});
}
