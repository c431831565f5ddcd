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
#include "qmcrad/scene/surface.hpp"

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

// The MTL glass rule (import.hpp): the transparent models 4, 6, 7 and 9 with Tf, or else
// 1 - d, as the tint of a lossless pane of index Ni (1.52 where absent or 1).
TEST(Mtl, GlassFromTransparentModels) {
  const auto loaded = sc::load_scene(fixture("glass/panes.obj"));
  const sc::Scene& s = loaded.scene;
  ASSERT_EQ(s.triangle_count(), 5u);
  const double lim = sc::pane_limit(1.52);
  EXPECT_TRUE(s.material_of(0).is_glass());  // clear: Tf 0.96, Ni 1.52
  EXPECT_NEAR(s.material_of(0).transmittance.g, 0.96 * lim, 1e-15);
  EXPECT_NEAR(s.material_of(0).transmittance.g, 0.8816, 1e-4);  // clear float glass
  EXPECT_EQ(s.material_of(0).ior, 1.52);
  EXPECT_TRUE(s.material_of(1).is_glass());  // dissolved: 1 - d
  EXPECT_NEAR(s.material_of(1).transmittance.r, 0.75 * lim, 1e-15);
  EXPECT_EQ(s.material_of(1).ior, 1.52);
  EXPECT_TRUE(s.material_of(2).is_glass());  // tinted, Ni 1 read as 1.52
  EXPECT_NEAR(s.material_of(2).transmittance.g, 0.8 * lim, 1e-15);
  EXPECT_EQ(s.material_of(2).ior, 1.52);
  EXPECT_TRUE(s.material_of(3).diffuse());  // illum 4 that transmits nothing
  EXPECT_TRUE(has_warning(loaded.warnings, "material 'opaque4': illum 4 is a transparent model")) << all(loaded.warnings);
  EXPECT_TRUE(s.material_of(4).diffuse());  // d 0.5 with illum 2: not glass
  // Panes are two-sided, whatever the file (and OBJ's faces are one-sided).
  EXPECT_TRUE(s.is_two_sided(0) && s.is_two_sided(2));
  EXPECT_FALSE(s.is_two_sided(4));
  expect_error("glass/bad_dissolve.obj", Kind::Invalid, {"bad_dissolve.mtl:3:", "Tr 1.5 is not in [0, 1]"});
}
