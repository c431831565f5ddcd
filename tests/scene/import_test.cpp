// Every import path and every broken fixture (tests/scene/fixtures/). An unusable file
// must throw SceneError naming file, line and value; a usable one with problems warns.

#include "qmcrad/scene/import.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "helpers.hpp"
#include "qmcrad/scene/photometry.hpp"

namespace sc = qmcrad::scene;
using Kind = sc::SceneError::Kind;

using namespace qmcrad::scene::testing;

TEST(ImportObj, CubeWithMaterialsQuadsAndNegativeIndices) {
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

TEST(ImportObj, MtlRulesForLightsAndMirrors) {
  const auto loaded = sc::load_scene(fixture("materials.obj"));
  const sc::Scene& s = loaded.scene;
  ASSERT_EQ(s.triangle_count(), 6u);
  EXPECT_EQ(s.material_of(0).emission, (sc::Color{10, 9, 8}));
  EXPECT_TRUE(s.material_of(1).is_mirror());                      // illum 3
  EXPECT_EQ(s.material_of(1).reflectance, (sc::Color{1, 1, 1}));  // no Ks: a perfect mirror
  EXPECT_TRUE(s.material_of(2).is_mirror());                      // Ns >= 1000 with Ks
  EXPECT_EQ(s.material_of(2).reflectance, (sc::Color{0.9, 0.8, 0.7}));
  EXPECT_EQ(s.material_of(3).reflectance, (sc::Color{0.999, 0.999, 0.999}));  // Kd 1 clamped
  EXPECT_TRUE(has_warning(loaded.warnings, "materials.mtl:10: material 'bright': Kd")) << all(loaded.warnings);
  EXPECT_FALSE(s.material_of(4).is_mirror());  // an emitting mirror is an emitter
  EXPECT_TRUE(has_warning(loaded.warnings, "both a mirror and an emitter")) << all(loaded.warnings);
  // Lights: the lamp and both glowing faces, with power pi * L0 * area.
  ASSERT_EQ(s.lights().size(), 3u);
  EXPECT_NEAR(s.light_power()[0].r, M_PI * 10 * 0.5, 1e-12);
  EXPECT_NEAR(s.total_power().g, M_PI * (9 * 0.5 + 2 * s.area()[4]), 1e-12);
}

TEST(ImportObj, ConcavePolygonIsEarClipped) {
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

TEST(ImportObj, TextVariantsReadTheSame) {
  for (const char* name : {"forward_ref.obj", "continuation.obj", "crlf.obj", "utf8_bom.obj"}) {
    const auto loaded = sc::load_scene(fixture(name));
    EXPECT_EQ(loaded.scene.triangle_count(), 1u) << name;
    EXPECT_NEAR(loaded.scene.total_area(), 0.5, 1e-15) << name;
  }
}

TEST(ImportObj, BrokenFilesNameFileLineAndValue) {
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

TEST(ImportObj, VertexNormalsPerCorner) {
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

TEST(ImportObj, UsableProblemsAreWarnings) {
  const auto short_face = sc::load_scene(fixture("short_face.obj"));
  EXPECT_EQ(short_face.scene.triangle_count(), 1u);
  EXPECT_TRUE(has_warning(short_face.warnings, "short_face.obj:4: 1 face(s) with fewer than 3 vertices skipped"))
      << all(short_face.warnings);
  const auto missing_mtl = sc::load_scene(fixture("missing_mtl.obj"));
  EXPECT_TRUE(has_warning(missing_mtl.warnings, "missing_mtl.obj:1: material library 'nowhere.mtl' cannot be read"))
      << all(missing_mtl.warnings);
  EXPECT_EQ(missing_mtl.scene.material_of(0).reflectance, sc::default_material().reflectance);
  const auto missing_material = sc::load_scene(fixture("missing_material.obj"));
  EXPECT_TRUE(
      has_warning(missing_material.warnings,
                  "missing_material.obj:5: material 'nosuch' is defined neither in a material library nor in a scene file"))
      << all(missing_material.warnings);
  const auto unknown = sc::load_scene(fixture("unknown_keyword.obj"));
  EXPECT_TRUE(has_warning(unknown.warnings, "unknown keywords ignored: 'frobnicate'")) << all(unknown.warnings);
  EXPECT_TRUE(has_warning(unknown.warnings, "1 line/point element(s) ignored")) << all(unknown.warnings);
}

TEST(ImportPlyOffStl, PlyAsciiWithFaceColoursAndBinaryWithVertexColours) {
  const sc::MeshData ascii = sc::read_mesh(fixture("colored_ascii.ply"), true);
  EXPECT_EQ(ascii.polygons, 2u);
  EXPECT_EQ(ascii.polygons_triangulated, 1u);
  ASSERT_EQ(ascii.triangles.size(), 3u);
  EXPECT_EQ(ascii.materials[ascii.triangle_material[0]].reflectance, (sc::Color{0.999, 0, 0}));
  EXPECT_NEAR(ascii.materials[ascii.triangle_material[2]].reflectance.b, 1.0 / 255 * 255 * 0.999, 1e-3);
  // A channel of 255 is reflectance 0.999: said once, with what to do.
  EXPECT_EQ(std::count_if(ascii.warnings.begin(), ascii.warnings.end(),
                          [](const auto& w) { return w.message.find("colour channel 255") != std::string::npos; }),
            1);
  const sc::MeshData plain = sc::read_mesh(fixture("colored_ascii.ply"), false);
  EXPECT_EQ(plain.materials.size(), 1u);  // colours not asked for: the default material only
  const sc::MeshData binary = sc::read_mesh(fixture("tetra_binary.ply"), true);
  ASSERT_EQ(binary.triangles.size(), 4u);
  EXPECT_NEAR(binary.materials[binary.triangle_material[0]].reflectance.g, 150.0 / 255, 1e-12);
}

TEST(ImportPlyOffStl, PlyVertexNormals) {
  const sc::Scene s = sc::load_scene(fixture("normals.ply")).scene;
  ASSERT_EQ(s.triangle_count(), 2u);
  ASSERT_EQ(s.corner_normals().size(), 2u);
  const std::array<sc::Vec3, 4> given{{{-0.1, 0, 1}, {0.1, 0, 1}, {0, 0.1, 2}, {0, -0.1, 1}}};
  for (std::size_t t = 0; t < 2; ++t)
    for (std::size_t k = 0; k < 3; ++k) {
      // Stored as the file's floats.
      EXPECT_NEAR(s.corner_normals()[t][k].x, given[s.triangles()[t][k]].x, 1e-7);
      EXPECT_NEAR(s.corner_normals()[t][k].z, given[s.triangles()[t][k]].z, 1e-7);
    }
}

TEST(ImportPlyOffStl, OffAndStl) {
  for (const char* name : {"tetra.off", "tetra_ascii.stl", "tetra_binary.stl", "tetra_binary.ply"}) {
    const auto loaded = sc::load_scene(fixture(name));
    EXPECT_EQ(loaded.scene.triangle_count(), 4u) << name;
    EXPECT_NEAR(loaded.scene.total_area(), 1.5 + std::sqrt(3.0) / 2, 1e-6) << name;  // float files: 1e-6
    // Outward tetrahedron: the camera is framed outside.
    EXPECT_LT(loaded.scene.cameras()[0].eye.z, 0.0) << name;
  }
}

TEST(ImportPlyOffStl, BrokenFiles) {
  expect_error("huge_header.ply", Kind::Invalid, {"huge_header.ply:3:", "1000000000000"});
  expect_error("huge_header2.ply", Kind::Unreadable, {"huge_header2.ply", "100000000 vertices", "truncated"});
  expect_error("truncated_binary.ply", Kind::Unreadable,
               {"truncated_binary.ply", "truncated: the body ends inside element face 3"});
  expect_error("no_end_header.ply", Kind::Unreadable, {"no_end_header.ply", "no end_header"});
  expect_error("garbage.ply", Kind::Unreadable, {"garbage.ply"});
  expect_error("utf16.ply", Kind::Unreadable, {"utf16.ply", "not a PLY file"});
  expect_error("truncated.off", Kind::Unreadable, {"truncated.off:2:", "4 vertices and 4 faces"});
  expect_error("huge_header.off", Kind::Invalid, {"huge_header.off:2:", "1000000000000"});
  expect_error("bad_index.off", Kind::Invalid, {"bad_index.off:8:", "vertex index 7 out of range (4 vertices)"});
  expect_error("not_off.off", Kind::Unreadable, {"not_off.off:1:", "not an OFF file"});
  expect_error("truncated_binary.stl", Kind::Unreadable, {"truncated_binary.stl", "promises 4 triangles"});
  expect_error("huge_count.stl", Kind::Unreadable, {"huge_count.stl", "promises 4000000000 triangles"});
  // A word or NaN in an ascii body is an error naming line and token (OpenMesh's reader,
  // used before, went on with a garbage count: once a 16 GB allocation).
  expect_error("nan.ply", Kind::Invalid, {"nan.ply:11:", "'nan' is not finite"});
  expect_error("word.ply", Kind::Invalid, {"word.ply:10:", "'zero' is not a number"});
  expect_error("nan.off", Kind::Invalid, {"nan.off:3:", "'nan' is not finite"});
  // An empty file is read fine and holds nothing: invalid contents in every format (exit 2).
  expect_error("empty.ply", Kind::Invalid, {"empty.ply", "empty file"});
  expect_error("empty.off", Kind::Invalid, {"empty.off", "empty file"});
  expect_error("empty.stl", Kind::Invalid, {"empty.stl", "empty file"});
}

TEST(ImportSceneFile, EveryContractKey) {
  const auto loaded = sc::load_scene(fixture("scene.toml"));
  const sc::Scene& s = loaded.scene;
  EXPECT_TRUE(has_warning(loaded.warnings, "material 'chrome' is defined but no face uses it")) << all(loaded.warnings);
  EXPECT_EQ(s.triangle_count(), 16u);
  EXPECT_NEAR(s.total_area(), 6.0 * 4 + 1.5 + std::sqrt(3.0) / 2, 1e-9);  // the cube scaled by 2
  // cube.mtl's "white" is overridden by the scene file; its "red" is kept.
  EXPECT_EQ(s.material_of(0).reflectance, (sc::Color{0.75, 0.75, 0.75}));
  EXPECT_EQ(s.material_of(8).name, "red");
  // tetra.off names no material: the mesh default "lamp" applies, two-sided.
  EXPECT_EQ(s.material_of(12).emission, (sc::Color{5, 5, 5}));
  EXPECT_EQ(s.two_sided()[12], 1);
  EXPECT_EQ(s.two_sided()[0], 0);
  EXPECT_EQ(s.lights().size(), 4u);
  ASSERT_EQ(s.cameras().size(), 2u);
  EXPECT_EQ(s.cameras()[0].name, "main");
  EXPECT_EQ(s.cameras()[0].width, 64u);
  EXPECT_EQ(s.cameras()[0].fov_y, 40.0);
  EXPECT_EQ(s.cameras()[1].up, (sc::Vec3{0, 1, 0}));  // default up
  EXPECT_EQ(s.solver_defaults().at("paths"), "100000");
  EXPECT_EQ(s.solver_defaults().at("sequence"), "sobol");
  EXPECT_EQ(s.render_defaults().at("spp"), "4");
}

TEST(ImportSceneFile, BrokenFiles) {
  expect_error("bad_syntax.toml", Kind::Invalid, {"bad_syntax.toml:4:"});
  expect_error("no_file.toml", Kind::Invalid, {"no_file.toml:1:", "needs a file"});
  expect_error("missing_mesh.toml", Kind::Unreadable, {"missing_mesh.toml:1:", "nowhere.obj", "cannot open"});
  expect_error("missing_default.toml", Kind::Invalid, {"missing_default.toml:1:", "'nosuch'"});
  expect_error("up_parallel.toml", Kind::Invalid, {"up_parallel.toml:3:", "parallel"});
  expect_error("zero_fov.toml", Kind::Invalid, {"zero_fov.toml:3:", "fov_y 0"});
  expect_error("rho_one.toml", Kind::Invalid, {"rho_one.toml:3:", "below 1"});
  expect_error("negative_scale.toml", Kind::Invalid, {"negative_scale.toml:3:", "scale -1"});
  expect_error("no_meshes.toml", Kind::Invalid, {"no_meshes.toml", "no [[meshes]]"});
  expect_error("zero_width.toml", Kind::Invalid, {"zero_width.toml:6:", "width"});
  expect_error("bad_type.toml", Kind::Invalid, {"bad_type.toml:4:", "reflectance"});
  expect_error("utf16.toml", Kind::Unreadable, {"utf16.toml", "UTF-16"});
  expect_error("empty.toml", Kind::Invalid, {"empty.toml", "no [[meshes]]"});
}

TEST(ImportSceneFile, UnknownKeysAreWarnings) {
  const auto loaded = sc::load_scene(fixture("unknown_keys.toml"));
  EXPECT_TRUE(has_warning(loaded.warnings, "unknown_keys.toml:3: unknown key 'scael' in [[meshes]]")) << all(loaded.warnings);
  EXPECT_TRUE(has_warning(loaded.warnings, "unknown key 'camera' in the scene file")) << all(loaded.warnings);
}

TEST(Scene, FingerprintIsStableAndSensitive) {
  const auto a = sc::load_scene(fixture("cube.obj")).scene;
  const auto b = sc::load_scene(fixture("cube.obj")).scene;
  EXPECT_EQ(a.fingerprint(), b.fingerprint());
  // The scene made again of its description, edited.
  auto edited = [&](const auto& edit) {
    sc::SceneDescription d = a.description();
    edit(d);
    return sc::Scene(std::move(d));
  };
  EXPECT_EQ(edited([](sc::SceneDescription&) {}).fingerprint(), a.fingerprint());
  EXPECT_NE(edited([](sc::SceneDescription& d) { d.vertices[3].x += 1e-12; }).fingerprint(), a.fingerprint());
  EXPECT_NE(edited([](sc::SceneDescription& d) { d.materials[0].reflectance.r = 0.71; }).fingerprint(), a.fingerprint());
  // Names do not change a solution, nor do cameras.
  EXPECT_EQ(edited([](sc::SceneDescription& d) { d.materials[0].name = "other"; }).fingerprint(), a.fingerprint());
  EXPECT_EQ(edited([](sc::SceneDescription& d) { d.cameras[0].fov_y = 10; }).fingerprint(), a.fingerprint());
}

TEST(SceneFile, LightsInLumensAndCandelasPerSquareMetre) {
  // 1000 lm over the cube's 1 m^2 light (one-sided): 179 lm/W x pi x Y(L) x 1 m^2 = 1000,
  // the colour (1, 0.9, 0.7) kept as the hue.
  const auto lm = sc::load_scene(fixture("photometric/lumens.toml"));
  ASSERT_EQ(lm.scene.lights().size(), 2u);
  const sc::Material& light = lm.scene.material_of(lm.scene.lights()[0]);
  double flux = 0;
  for (std::uint32_t t : lm.scene.lights())
    flux += sc::kLuminousEfficacy * M_PI * sc::luma(lm.scene.material_of(t).emission) * lm.scene.area()[t];
  EXPECT_NEAR(flux, 1000, 1e-9);
  EXPECT_NEAR(light.emission.g / light.emission.r, 0.9, 1e-12);
  EXPECT_NEAR(light.emission.b / light.emission.r, 0.7, 1e-12);
  // lumens is per light: two lamps of one material (1 and 0.5 m^2, apart) emit 800 lm
  // each, the smaller one at twice the radiance (a copy of the material, the same name).
  const auto two = sc::load_scene(fixture("photometric/two_lamps.toml"));
  ASSERT_EQ(two.scene.lights().size(), 4u);
  std::map<std::uint32_t, double> per_material;
  for (std::uint32_t t : two.scene.lights())
    per_material[two.scene.triangle_material()[t]] +=
        sc::kLuminousEfficacy * M_PI * sc::luma(two.scene.material_of(t).emission) * two.scene.area()[t];
  ASSERT_EQ(per_material.size(), 2u);
  for (const auto& [m, phi] : per_material) {
    EXPECT_NEAR(phi, 800, 1e-9) << m;
    EXPECT_EQ(two.scene.materials()[m].name, "lamp");
  }
  // 500 cd/m^2, white.
  const auto cd = sc::load_scene(fixture("photometric/luminance.toml"));
  const sc::Material& lamp = cd.scene.material_of(cd.scene.lights()[0]);
  EXPECT_NEAR(sc::luminance_cd(lamp.emission), 500, 1e-9);
  EXPECT_NEAR(lamp.emission.r, lamp.emission.b, 1e-15);
  // Broken: each named where it is.
  expect_error("photometric/both.toml", Kind::Invalid, {"both.toml:5:", "both lumens and luminance"});
  expect_error("photometric/no_colour.toml", Kind::Invalid, {"no_colour.toml:5:", "no luminance to scale"});
  expect_error("photometric/mirror_lumens.toml", Kind::Invalid, {"mirror_lumens.toml:5:", "mirrors do not emit"});
  expect_error("photometric/zero_lumens.toml", Kind::Invalid, {"zero_lumens.toml:4:", "lumens 0", "must be positive"});
}

TEST(SceneFile, LightSourcesInCandelaLumensAndLux) {
  const auto loaded = sc::load_scene(fixture("lights/lights.toml"));
  const sc::Scene& s = loaded.scene;
  EXPECT_TRUE(s.lights().empty());  // no material emits
  EXPECT_TRUE(s.has_light());
  ASSERT_EQ(s.light_sources().size(), 3u);
  EXPECT_TRUE(loaded.warnings.empty()) << loaded.warnings[0].str();
  // 1000 cd: Y = 1000 / 179 W/sr, the colour's hue kept.
  const sc::Light& bulb = s.light_sources()[0];
  EXPECT_EQ(bulb.kind, sc::Light::Kind::Point);
  EXPECT_EQ(bulb.name, "bulb");
  EXPECT_NEAR(sc::luma(bulb.intensity) * sc::kLuminousEfficacy, 1000, 1e-9);
  EXPECT_NEAR(bulb.intensity.g / bulb.intensity.r, 0.9, 1e-12);
  // 800 lm from a spot of cones 20 and 40 degrees: the flux I Omega_f, unnamed: light1.
  const sc::Light& spot = s.light_sources()[1];
  EXPECT_EQ(spot.kind, sc::Light::Kind::Spot);
  EXPECT_EQ(spot.name, "light1");
  EXPECT_NEAR(spot.direction.y, -1, 1e-15);  // normalised
  EXPECT_NEAR(spot.inner_cone, 20 * M_PI / 180, 1e-15);
  EXPECT_NEAR(spot.outer_cone, 40 * M_PI / 180, 1e-15);
  EXPECT_NEAR(sc::luma(spot.intensity) * sc::kLuminousEfficacy * sc::intensity_solid_angle(spot), 800, 1e-9);
  EXPECT_NEAR(spot.intensity.r, spot.intensity.b, 1e-15);  // white
  // 50000 lx of parallel light.
  const sc::Light& sun = s.light_sources()[2];
  EXPECT_EQ(sun.kind, sc::Light::Kind::Directional);
  EXPECT_NEAR(sc::illuminance_lux(sun.irradiance), 50000, 1e-9);
  EXPECT_NEAR(sc::length(sun.direction), 1, 1e-15);
  // The lights are part of what a solution depends on.
  sc::SceneDescription moved = s.description();
  moved.light_sources[0].position.x += 0.1;
  EXPECT_NE(sc::Scene(std::move(moved)).fingerprint(), s.fingerprint());
  // Broken: each named where it is.
  expect_error("lights/no_type.toml", Kind::Invalid, {"no_type.toml:4:", "needs a type"});
  expect_error("lights/unknown_type.toml", Kind::Invalid, {"unknown_type.toml:5:", "unknown type 'area'"});
  expect_error("lights/spot_no_direction.toml", Kind::Invalid, {"spot_no_direction.toml:4:", "needs a direction"});
  expect_error("lights/both_strengths.toml", Kind::Invalid, {"both_strengths.toml:8:", "both intensity and lumens"});
  expect_error("lights/bad_cones.toml", Kind::Invalid, {"bad_cones.toml:4:", "inner 50", "outer 30", "0 <= inner <= outer"});
  expect_error("lights/directional_lumens.toml", Kind::Invalid, {"directional_lumens.toml:7:", "by its illuminance"});
  expect_error("lights/same_name.toml", Kind::Invalid, {"same_name.toml:10:", "a second light named 'a'"});
  expect_error("lights/negative_intensity.toml", Kind::Invalid, {"negative_intensity.toml:7:", "intensity -5", ">= 0"});
  expect_error("lights/black.toml", Kind::Invalid, {"black.toml:8:", "luminance (Y) above 0"});
  expect_error("lights/zero_direction.toml", Kind::Invalid, {"zero_direction.toml:4:", "zero vector"});
  expect_error("lights/not_tables.toml", Kind::Invalid, {"not_tables.toml:1:", "array of tables"});
  const auto unknown = sc::load_scene(fixture("lights/unknown_key.toml"));
  EXPECT_TRUE(has_warning(unknown.warnings, "unknown key 'brightness'"));
}

TEST(SceneFile, LuminairesFromPhotometricFiles) {
  const auto loaded = sc::load_scene(fixture("lights/luminaires.toml"));
  const sc::Scene& s = loaded.scene;
  ASSERT_EQ(s.light_sources().size(), 3u);
  const sc::Light &a = s.light_sources()[0], &b = s.light_sources()[1], &e = s.light_sources()[2];
  EXPECT_EQ(a.kind, sc::Light::Kind::Goniometric);
  EXPECT_EQ(a.table, b.table);    // one file, read once
  EXPECT_NEAR(a.c0.x, 1, 1e-15);  // made perpendicular to the nadir
  EXPECT_NEAR(a.c0.y, 0, 1e-15);
  // As measured: 1 W/sr per 179 cd; scaled to 500 lm with a warm hue.
  EXPECT_NEAR(sc::luma(a.intensity) * sc::kLuminousEfficacy, 1, 1e-12);
  EXPECT_NEAR(sc::kLuminousEfficacy * sc::luma(b.intensity) * sc::intensity_solid_angle(b), 500, 1e-9);
  EXPECT_NEAR(b.intensity.b / b.intensity.r, 0.6, 1e-12);
  EXPECT_EQ(e.table->format, "EULUMDAT");
  EXPECT_NEAR(sc::intensity_solid_angle(a), a.table->flux, 0);
  expect_error("lights/missing_ies.toml", Kind::Unreadable, {"missing_ies.toml:5:", "nowhere.ies", "does not exist"});
  expect_error("lights/spot_ies.toml", Kind::Invalid, {"spot_ies.toml:6:", "a light with ies is goniometric"});
  expect_error("lights/c0_parallel.toml", Kind::Invalid, {"c0_parallel.toml:4:", "c0 must not be parallel"});
  expect_error("lights/broken_ies.toml", Kind::Invalid, {"negative.ies:9:", "candela -5"});
}

TEST(SceneFile, ASkyOfItsHorizontalIlluminance) {
  const auto loaded = sc::load_scene(fixture("lights/sky.toml"));
  ASSERT_EQ(loaded.scene.light_sources().size(), 1u);
  const sc::Light& sky = loaded.scene.light_sources()[0];
  EXPECT_EQ(sky.kind, sc::Light::Kind::Sky);
  EXPECT_EQ(sky.name, "sky");
  EXPECT_EQ(sky.sky_model, sc::Light::SkyModel::Overcast);
  EXPECT_NEAR(sc::illuminance_lux(sky.irradiance), 10000, 1e-9);
  EXPECT_NEAR(sky.direction.z, 1, 1e-15);  // up, normalised
  // The CIE overcast sky: the zenith three times as bright as the horizon; nothing below.
  const sc::Color zenith = sc::sky_radiance(sky, {0, 0, 1}), horizon = sc::sky_radiance(sky, {1, 0, 1e-12});
  EXPECT_NEAR(zenith.g / horizon.g, 3, 1e-9);
  EXPECT_NEAR(sc::luma(zenith), 9 * sc::luma(sky.irradiance) / (7 * M_PI), 1e-12);  // Lz = 9 E_h / (7 pi)
  EXPECT_EQ(sc::sky_radiance(sky, {0, 0, -1}).sum(), 0);
  expect_error("lights/sky_unknown_type.toml", Kind::Invalid, {"sky_unknown_type.toml:5:", "unknown type 'clear'"});
  expect_error("lights/sky_no_illuminance.toml", Kind::Invalid, {"sky_no_illuminance.toml:4:", "[sky] needs an illuminance"});
}

TEST(SceneFile, WorkPlaneGrids) {
  const sc::Scene s = sc::load_scene(fixture("lights/grids.toml")).scene;
  ASSERT_EQ(s.grids().size(), 2u);
  // EN 12464-1's p = 0.2 x 5^log10(d): 0.526 m for d = 4 (the office's floor, 5 x 4 m,
  // less its 0.5 m band), 1 m for d = 10.
  EXPECT_NEAR(sc::en12464_spacing(4), 0.2 * std::pow(5.0, std::log10(4.0)), 1e-15);
  EXPECT_NEAR(sc::en12464_spacing(10), 1, 1e-15);
  const sc::GridPoints desk = sc::grid_points(s, s.grids()[1]);
  EXPECT_EQ(desk.nu, 5u);
  EXPECT_EQ(desk.nv, 3u);
  EXPECT_EQ(desk.points.size(), 15u);
  EXPECT_NEAR(desk.points[0].x.x, 1.1, 1e-12);  // the first cell's centre
  EXPECT_NEAR(desk.points[0].x.z, 0.9, 1e-12);
  EXPECT_NEAR(desk.points[0].n.y, 1, 1e-15);  // cross(u, v) = cross(+x, -z) = +y
  // Over the two surfaces named floor (x 0..5 and the L at x 10..12): no points between
  // them or over the L's missing square, some over each.
  const sc::GridPoints floor = sc::grid_points(s, s.grids()[0]);
  int office = 0, l_shape = 0;
  for (const sc::GridPoint& p : floor.points) {
    EXPECT_NEAR(p.x.y, 0.75, 1e-12);
    EXPECT_FALSE(p.x.x > 5 && p.x.x < 10) << p.x.x;
    EXPECT_FALSE(p.x.x > 11 && p.x.z > 1) << p.x.x << " " << p.x.z;  // over the L's gap
    (p.x.x < 5 ? office : l_shape) += 1;
  }
  EXPECT_GT(office, 8);  // cells of about 1 m: the two floors together are 12 m long
  EXPECT_GT(l_shape, 2);
  expect_error("lights/grid_not_planar.toml", Kind::Invalid, {"grid_not_planar.toml:4:", "surface 'room' is not planar"});
  expect_error("lights/grid_no_surface.toml", Kind::Invalid, {"grid_no_surface.toml:4:", "no surface named 'attic'"});
  expect_error("lights/grid_band.toml", Kind::Invalid, {"grid_band.toml:4:", "the band of 0.6", "leaves nothing"});
  expect_error("lights/grid_too_fine.toml", Kind::Invalid, {"grid_too_fine.toml:4:", "cells, more than 1048576"});
}

// Fuzzing findings, each with its input kept as a fixture (and a seed of fuzz/):
// an OFF line joined by a trailing backslash was read from a freed buffer
// (fuzz_joined_lines.off: a use after free under ASan); a PLY element of no properties
// was counted through item by item (fuzz_empty_elements.ply promises 10^8: a hang).
TEST(ImportOff, AJoinedLineKeepsItsValues) {
  const auto loaded = sc::load_scene(fixture("joined_face.off"));
  ASSERT_EQ(loaded.scene.triangle_count(), 2u);
  EXPECT_EQ(loaded.scene.triangles()[0], (std::array<std::uint32_t, 3>{0, 1, 2}));
  EXPECT_EQ(loaded.scene.triangles()[1], (std::array<std::uint32_t, 3>{1, 3, 2}));
  EXPECT_THROW(sc::load_scene(fixture("fuzz_joined_lines.off")), sc::SceneError);
}

TEST(ImportPly, ElementsOfNoPropertiesAreSkipped) {
  const auto loaded = sc::load_scene(fixture("empty_elements.ply"));
  EXPECT_EQ(loaded.scene.triangle_count(), 1u);
  EXPECT_THROW(sc::load_scene(fixture("fuzz_empty_elements.ply")), sc::SceneError);
}

namespace {

// An axis-aligned box [0, 2] x [0, 1] x [0, 3] of 12 triangles, normals in (a room) or out,
// leaving out the faces named in skip ("-x", "+x", "-y", "+y", "-z", "+z").
sc::Scene box(bool inward, const std::set<std::string>& skip = {}) {
  sc::SceneDescription s_d;
  s_d.materials = {{"wall", sc::MaterialKind::Diffuse, {0.5, 0.5, 0.5}, {}}};
  auto quad = [&](sc::Vec3 a, sc::Vec3 b, sc::Vec3 c, sc::Vec3 d) {  // counter-clockwise seen from outside
    const auto n = static_cast<std::uint32_t>(s_d.vertices.size());
    for (const sc::Vec3& v : {a, b, c, d}) s_d.vertices.push_back(v);
    if (inward) {
      s_d.triangles.push_back({n, n + 2, n + 1});
      s_d.triangles.push_back({n, n + 3, n + 2});
    } else {
      s_d.triangles.push_back({n, n + 1, n + 2});
      s_d.triangles.push_back({n, n + 2, n + 3});
    }
  };
  const double X = 2, Y = 1, Z = 3;
  if (!skip.count("-z")) quad({0, 0, 0}, {0, Y, 0}, {X, Y, 0}, {X, 0, 0});
  if (!skip.count("+z")) quad({0, 0, Z}, {X, 0, Z}, {X, Y, Z}, {0, Y, Z});
  if (!skip.count("-x")) quad({0, 0, 0}, {0, 0, Z}, {0, Y, Z}, {0, Y, 0});
  if (!skip.count("+x")) quad({X, 0, 0}, {X, Y, 0}, {X, Y, Z}, {X, 0, Z});
  if (!skip.count("-y")) quad({0, 0, 0}, {X, 0, 0}, {X, 0, Z}, {0, 0, Z});
  if (!skip.count("+y")) quad({0, Y, 0}, {0, Y, Z}, {X, Y, Z}, {X, Y, 0});
  s_d.triangle_material.assign(s_d.triangles.size(), 0);
  sc::Scene s(std::move(s_d));
  return s;
}

bool inside(const sc::Camera& c, const sc::Scene& s) {
  return c.eye.x > s.bounds().lo.x && c.eye.x < s.bounds().hi.x && c.eye.y > s.bounds().lo.y && c.eye.y < s.bounds().hi.y &&
         c.eye.z > s.bounds().lo.z && c.eye.z < s.bounds().hi.z;
}

}  // namespace

TEST(Scene, AnAutomaticCameraGoesInsideOnlyAClosedRoom) {
  const sc::Scene room = box(true);
  EXPECT_TRUE(inside(sc::frame_camera(room), room));
  EXPECT_TRUE(inside(sc::frame_camera(room, sc::Framing::GltfFront), room));
  // A room without its +z wall, a box seen from outside, and a backdrop (two walls facing
  // the centre, the rest missing) are framed from outside: from -z, or from +z looking
  // down -z for glTF; the bounding sphere (radius 1.87) in 40 degrees: 5.47 from the centre.
  for (const sc::Scene& s : {box(true, {"+z"}), box(false), box(true, {"+z", "-x", "+x", "-y", "+y"})}) {
    const sc::Camera minus = sc::frame_camera(s), front = sc::frame_camera(s, sc::Framing::GltfFront);
    EXPECT_FALSE(inside(minus, s));
    EXPECT_LT(minus.eye.z, s.bounds().lo.z);
    EXPECT_GT(front.eye.z, s.bounds().hi.z);
    const double r = 0.5 * s.bounds().diagonal();
    EXPECT_NEAR(front.eye.z - s.bounds().centre().z, r / std::sin(20 * M_PI / 180), 1e-9);
    EXPECT_EQ(front.look_at, s.bounds().centre());
  }
}
