// Wavefront MTL (io/mtl.cpp): what a material library's statements make.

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

TEST(Mtl, RulesForLightsAndMirrors) {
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
