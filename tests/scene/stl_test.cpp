// STL (io/stl.cpp), ascii and binary, and its broken fixtures.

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
TEST(Stl, BrokenFiles) {
  expect_error("truncated_binary.stl", Kind::Unreadable, {"truncated_binary.stl", "promises 4 triangles"});
  expect_error("huge_count.stl", Kind::Unreadable, {"huge_count.stl", "promises 4000000000 triangles"});
  expect_error("empty.stl", Kind::Invalid, {"empty.stl", "empty file"});
}
