// Import by extension (io/import.cpp: read_mesh, load_scene): every format of one
// tetrahedron reads the same.

#include "qmcrad/scene/import.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "qmcrad/scene/photometry.hpp"

#include "helpers.hpp"

namespace sc = qmcrad::scene;
using Kind = sc::SceneError::Kind;

using namespace qmcrad::scene::testing;

TEST(Import, EveryFormatOfATetrahedronReadsTheSame) {
  for (const char* name : {"tetra.off", "tetra_ascii.stl", "tetra_binary.stl", "tetra_binary.ply"}) {
    const auto loaded = sc::load_scene(fixture(name));
    EXPECT_EQ(loaded.scene.triangle_count(), 4u) << name;
    EXPECT_NEAR(loaded.scene.total_area(), 1.5 + std::sqrt(3.0) / 2, 1e-6) << name;  // float files: 1e-6
    // Outward tetrahedron: the camera is framed outside.
    EXPECT_LT(loaded.scene.cameras()[0].eye.z, 0.0) << name;
  }
}
