// The files users have: awkward but valid variants of every format are read, broken ones
// are refused with one exit-code kind per failure, and none hangs (fixtures/users/).

#include <chrono>
#include <cmath>
#include <filesystem>
#include <set>

#include <gtest/gtest.h>

#include "qmcrad/scene/export.hpp"
#include "qmcrad/scene/import.hpp"
#include "qmcrad/scene/validate.hpp"

#include "helpers.hpp"

namespace sc = qmcrad::scene;
using namespace qmcrad::scene::testing;
using Kind = sc::SceneError::Kind;

namespace {

std::string user(const std::string& name) { return "users/" + name; }

std::set<std::string> material_names(const sc::Scene& s) {
  std::set<std::string> names;
  for (std::size_t t = 0; t < s.triangle_count(); ++t) names.insert(s.material_of(t).name);
  return names;
}

}  // namespace

// A name is the rest of its line from the name's first character: "newmtl mtl" is 'mtl'
// (not 'mtl mtl', which a search for the name's text finds inside the keyword), 'e' keeps
// its emission, a name may hold spaces and be followed by a comment.
TEST(UserFiles, MaterialNamesAreExact) {
  const auto loaded = sc::load_scene(fixture(user("names.obj")));
  const sc::Scene& s = loaded.scene;
  EXPECT_EQ(material_names(s), (std::set<std::string>{"mtl", "my white", "e"}));
  EXPECT_EQ(s.lights().size(), 2u);  // the 'e' quad
  EXPECT_EQ(s.material_of(0).reflectance, (sc::Color{0.5, 0.5, 0.5}));
  EXPECT_EQ(s.material_of(4).reflectance, (sc::Color{0.7, 0.7, 0.7}));
  // The unnamed newmtl is a warning, not an error.
  EXPECT_TRUE(has_warning(loaded.warnings, "names.mtl:8: newmtl without a name")) << all(loaded.warnings);
  EXPECT_EQ(loaded.warnings.size(), 1u) << all(loaded.warnings);
}

// A scene file overrides 'mtl' by its exact name and defines a material that only a
// usemtl names: both apply, and neither is reported as missing or unused.
TEST(UserFiles, SceneFileMaterialsByExactName) {
  const auto loaded = sc::load_scene(fixture(user("names.toml")));
  const sc::Scene& s = loaded.scene;
  EXPECT_EQ(s.material_of(0).reflectance, (sc::Color{0.25, 0.25, 0.25}));
  EXPECT_EQ(s.material_of(s.triangle_count() - 1).name, "scene only");
  EXPECT_EQ(s.material_of(s.triangle_count() - 1).reflectance, (sc::Color{0.125, 0.125, 0.125}));
  EXPECT_FALSE(has_warning(loaded.warnings, "defined neither")) << all(loaded.warnings);
  EXPECT_FALSE(has_warning(loaded.warnings, "no face uses it")) << all(loaded.warnings);
}

// Clean's OBJ output reads back with the same names, pass after pass.
TEST(UserFiles, CleanKeepsMaterialNames) {
  const auto dir = std::filesystem::temp_directory_path() / "qmcrad_user_files_clean";
  std::filesystem::create_directories(dir);
  std::string in = fixture(user("names.obj"));
  for (int pass = 0; pass < 3; ++pass) {
    const auto loaded = sc::load_scene(in);
    const std::string out = (dir / ("pass" + std::to_string(pass) + ".obj")).string();
    sc::write_mesh(sc::clean(loaded.scene).scene, out);
    EXPECT_EQ(material_names(sc::load_scene(out).scene), (std::set<std::string>{"mtl", "my white", "e"})) << "pass " << pass;
    in = out;
  }
}

namespace {

const double kTetraArea = 1.5 + std::sqrt(3.0) / 2;

struct Valid {
  const char* file;
  std::size_t triangles;
  double area;
  const char* warning;  // a warning the file must give, or nullptr for none at all
};

// Awkward but valid files of every format: each is read, whole, in well under a second.
const Valid kValid[] = {
    {"format_no_version.ply", 1, 0.5, "format line has no version; read as PLY 1.0"},
    {"stray_header_line.ply", 1, 0.5, "stray_header_line.ply:3: 1 header line(s) without a PLY keyword ignored"},
    {"binary_no_version.ply", 4, kTetraArea, "format line has no version"},
    {"big_endian_faces_first.ply", 4, kTetraArea, nullptr},
    {"face_texcoords.ply", 2, 1.0, nullptr},
    {"tristrips.ply", 4, 2.0, nullptr},
    {"float_vertex_colors.ply", 1, 0.5, nullptr},
    {"comment_first.off", 4, kTetraArea, nullptr},
    {"counts_on_keyword_line.off", 4, kTetraArea, nullptr},
    {"leading_whitespace.off", 4, kTetraArea, nullptr},
    {"face_colors.off", 4, kTetraArea, nullptr},
    {"coff_noff.off", 4, kTetraArea, nullptr},
    {"homogeneous.off", 4, kTetraArea, nullptr},
    {"binary.off", 4, kTetraArea, nullptr},
    {"complex_edges.stl", 5, kTetraArea + 0.5 * std::sqrt(1.25), nullptr},  // a fin on an edge of the tetrahedron
    {"binary_says_solid.stl", 4, kTetraArea, nullptr},
    {"two_solids.stl", 4, kTetraArea, nullptr},
    // 0.25 m^2 less the 59-gon hole (radius 0.05 m): ear clipping, not a fan (3.22 m^2).
    {"keyhole.obj", 64, 0.25 - 0.5 * 59 * 0.05 * 0.05 * std::sin(2 * 3.14159265358979323846 / 59), nullptr},
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

TEST(UserFiles, ValidVariantsAreRead) {
  for (const Valid& v : kValid) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto loaded = sc::load_scene(fixture(user(v.file)));
    // A hang guard, not a benchmark: each of these files takes milliseconds; OpenMesh, used
    // before, looped forever on the first two and took 4.5 s on comment_first.off.
    EXPECT_LT(seconds_since(t0), 1.0) << v.file;
    EXPECT_EQ(loaded.scene.triangle_count(), v.triangles) << v.file;
    // Float files hold their coordinates to 1e-7; the area to 1e-6 relative.
    EXPECT_NEAR(loaded.scene.total_area(), v.area, 1e-6 * v.area) << v.file;
    if (v.warning)
      EXPECT_TRUE(has_warning(loaded.warnings, v.warning)) << v.file << ":\n" << all(loaded.warnings);
    else
      EXPECT_TRUE(loaded.warnings.empty()) << v.file << ":\n" << all(loaded.warnings);
  }
}

// What the variants carry besides geometry: colours, winding, strips' orientation.
TEST(UserFiles, ColoursAndWindingOfTheVariants) {
  const sc::MeshData off = sc::read_mesh(fixture(user("face_colors.off")), true);
  ASSERT_EQ(off.triangles.size(), 4u);
  EXPECT_EQ(off.materials[off.triangle_material[0]].reflectance, (sc::Color{0.999, 0, 0}));
  EXPECT_EQ(off.materials[off.triangle_material[2]].reflectance, (sc::Color{0, 0, 0.999}));  // RGBA: alpha ignored
  EXPECT_NEAR(off.materials[off.triangle_material[3]].reflectance.g, 128.0 / 255, 1e-12);    // floats in [0, 1]
  const sc::MeshData coff = sc::read_mesh(fixture(user("coff_noff.off")), true);
  EXPECT_EQ(coff.materials[coff.triangle_material[0]].reflectance, (sc::Color{0.999, 0, 0}));
  const sc::MeshData ply = sc::read_mesh(fixture(user("float_vertex_colors.ply")), true);
  EXPECT_EQ(ply.materials[ply.triangle_material[0]].reflectance, (sc::Color{0.999, 0, 0}));
  // Every triangle of the strip faces +z, as its first (0, 2, 1) does.
  const auto strips = sc::load_scene(fixture(user("tristrips.ply")));
  for (std::size_t t = 0; t < strips.scene.triangle_count(); ++t) EXPECT_GT(strips.scene.normal()[t].z, 0.0) << t;
  // The tetrahedra are outward whichever way they were stored.
  for (const char* name : {"big_endian_faces_first.ply", "homogeneous.off", "binary.off", "two_solids.stl"})
    EXPECT_LT(sc::load_scene(fixture(user(name))).scene.cameras()[0].eye.z, 0.0) << name;
}

TEST(UserFiles, BrokenVariantsAreRefusedByKind) {
  const auto t0 = std::chrono::steady_clock::now();
  // Unreadable (exit 4): not the format, or truncated.
  expect_error(user("bad_format.ply"), Kind::Unreadable, {"bad_format.ply:2:", "unknown PLY format 'binary'"});
  expect_error(user("no_format.ply"), Kind::Unreadable, {"no_format.ply:2:", "no format line"});
  expect_error(user("short_list.ply"), Kind::Unreadable, {"short_list.ply:", "truncated: the body ends inside element face 0"});
  expect_error(user("no_counts.off"), Kind::Unreadable, {"no_counts.off:1:", "counts missing"});
  expect_error(user("truncated_loop.stl"), Kind::Unreadable, {"truncated_loop.stl:3:", "no endloop"});
  // Invalid contents (exit 2).
  expect_error(user("no_version_bad_index.ply"), Kind::Invalid,
               {"no_version_bad_index.ply:13:", "vertex index 5 out of range (3 vertices)"});
  expect_error(user("no_z.ply"), Kind::Invalid, {"no_z.ply:3:", "needs x, y and z"});
  expect_error(user("list_count_not_integer.ply"), Kind::Invalid,
               {"list_count_not_integer.ply:11:", "(vertex 0) '7.9' is not an integer"});
  expect_error(user("list_count_out_of_range.ply"), Kind::Invalid,
               {"list_count_out_of_range.ply:14:", "(face 0) '5555", "out of its property's type's range [0, 255]"});
  expect_error(user("short_face_list.off"), Kind::Invalid, {"short_face_list.off:7:", "promises 4 vertices but lists 3"});
  expect_error(user("four_d.off"), Kind::Invalid, {"four_d.off:3:", "dimension 4"});
  expect_error(user("w_zero.off"), Kind::Invalid, {"w_zero.off:4:", "w = 0"});
  expect_error(user("vertex_outside_loop.stl"), Kind::Invalid, {"vertex_outside_loop.stl:2:", "vertex outside an 'outer loop'"});
  expect_error(user("unknown_keyword.stl"), Kind::Invalid, {"unknown_keyword.stl:9:", "unknown ascii STL keyword 'frobnicate'"});
  expect_error(user("no_facets.stl"), Kind::Invalid, {"no_facets.stl", "no vertices and no faces"});
  EXPECT_LT(seconds_since(t0), 1.0);  // hang guard for all of them together
}
