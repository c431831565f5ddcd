// The files users have: awkward but valid variants of every format are read, broken ones
// are refused with one exit-code kind per failure, and none hangs (fixtures/users/).

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <set>

#include "helpers.hpp"
#include "qmcrad/scene/import.hpp"
#include "qmcrad/scene/validate.hpp"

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
  EXPECT_EQ(s.lights.size(), 2u);  // the 'e' quad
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
