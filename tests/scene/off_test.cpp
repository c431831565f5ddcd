// OFF (io/off.cpp) and its broken fixtures.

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

// Each broken file an error naming the file, the line where there is one, and the value;
// an empty file is read and holds nothing (invalid contents).
TEST(Off, BrokenFiles) {
  expect_error("truncated.off", Kind::Unreadable, {"truncated.off:2:", "4 vertices and 4 faces"});
  expect_error("huge_header.off", Kind::Invalid, {"huge_header.off:2:", "1000000000000"});
  expect_error("bad_index.off", Kind::Invalid, {"bad_index.off:8:", "vertex index 7 out of range (4 vertices)"});
  expect_error("not_off.off", Kind::Unreadable, {"not_off.off:1:", "not an OFF file"});
  expect_error("nan.off", Kind::Invalid, {"nan.off:3:", "'nan' is not finite"});
  expect_error("empty.off", Kind::Invalid, {"empty.off", "empty file"});
}

// Fuzzing findings, each with its input kept as a fixture (and a seed of fuzz/):
// an OFF line joined by a trailing backslash was read from a freed buffer
// (fuzz_joined_lines.off: a use after free under ASan); a PLY element of no properties
// was counted through item by item (fuzz_empty_elements.ply promises 10^8: a hang).
TEST(Off, AJoinedLineKeepsItsValues) {
  const auto loaded = sc::load_scene(fixture("joined_face.off"));
  ASSERT_EQ(loaded.scene.triangle_count(), 2u);
  EXPECT_EQ(loaded.scene.triangles()[0], (std::array<std::uint32_t, 3>{0, 1, 2}));
  EXPECT_EQ(loaded.scene.triangles()[1], (std::array<std::uint32_t, 3>{1, 3, 2}));
  EXPECT_THROW(sc::load_scene(fixture("fuzz_joined_lines.off")), sc::SceneError);
}
