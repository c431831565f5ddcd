// PLY (io/ply.cpp): ascii and binary, colours, normals, and every broken fixture.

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

TEST(Ply, AsciiWithFaceColoursAndBinaryWithVertexColours) {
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

TEST(Ply, VertexNormals) {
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

// Each broken file an error naming the file, the line where there is one, and the value;
// an empty file is read and holds nothing (invalid contents).
TEST(Ply, BrokenFiles) {
  expect_error("huge_header.ply", Kind::Invalid, {"huge_header.ply:3:", "1000000000000"});
  expect_error("huge_header2.ply", Kind::Unreadable, {"huge_header2.ply", "100000000 vertices", "truncated"});
  expect_error("truncated_binary.ply", Kind::Unreadable,
               {"truncated_binary.ply", "truncated: the body ends inside element face 3"});
  expect_error("no_end_header.ply", Kind::Unreadable, {"no_end_header.ply", "no end_header"});
  expect_error("garbage.ply", Kind::Unreadable, {"garbage.ply"});
  expect_error("utf16.ply", Kind::Unreadable, {"utf16.ply", "not a PLY file"});
  // A word or NaN in an ascii body is an error naming line and token (OpenMesh's reader,
  // used before, went on with a garbage count: once a 16 GB allocation).
  expect_error("nan.ply", Kind::Invalid, {"nan.ply:11:", "'nan' is not finite"});
  expect_error("word.ply", Kind::Invalid, {"word.ply:10:", "'zero' is not a number"});
  expect_error("empty.ply", Kind::Invalid, {"empty.ply", "empty file"});
}

TEST(Ply, ElementsOfNoPropertiesAreSkipped) {
  const auto loaded = sc::load_scene(fixture("empty_elements.ply"));
  EXPECT_EQ(loaded.scene.triangle_count(), 1u);
  EXPECT_THROW(sc::load_scene(fixture("fuzz_empty_elements.ply")), sc::SceneError);
}
