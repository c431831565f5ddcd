// A surface's response (surface.hpp): which lobes each kind has, their weights at a point
// (a texture's reflectance where it is textured), the unlit back, and the kind catalogue.
#include "qmcrad/scene/surface.hpp"

#include <set>
#include <string>

#include <gtest/gtest.h>

#include "qmcrad/scene/import.hpp"

#include "helpers.hpp"

namespace sc = qmcrad::scene;
using namespace qmcrad::scene::testing;

namespace {

// Two unit triangles at z = 0 facing +z: 0 diffuse (one-sided), 1 a mirror (two-sided).
sc::Scene two_kinds() {
  sc::SceneDescription s_d;
  s_d.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 0, 0}, {3, 0, 0}, {2, 1, 0}};
  s_d.triangles = {{0, 1, 2}, {3, 4, 5}};
  s_d.materials = {{"wall", sc::MaterialKind::Diffuse, {0.6, 0.5, 0.4}, {}},
                   {"glass", sc::MaterialKind::Mirror, {0.9, 0.8, 0.7}, {}}};
  s_d.triangle_material = {0, 1};
  s_d.two_sided = {0, 1};
  sc::Scene s(std::move(s_d));
  return s;
}

TEST(Surface, EachKindRespondsWithItsLobeAndWeight) {
  const sc::Scene s = two_kinds();
  const sc::Response d = sc::respond(s, 0, false, 0.2, 0.3);
  EXPECT_TRUE(d.lit);
  EXPECT_TRUE(d.lobes.has(sc::Lobes::kDiffuse));
  EXPECT_FALSE(d.lobes.has(sc::Lobes::kSpecular) || d.lobes.has(sc::Lobes::kTransmission));
  EXPECT_EQ(d.diffuse, (sc::Color{0.6, 0.5, 0.4}));
  EXPECT_EQ(d.specular, sc::Color{});
  const sc::Response m = sc::respond(s, 1, false, 0.2, 0.3);
  EXPECT_TRUE(m.lit);
  EXPECT_TRUE(m.lobes.has(sc::Lobes::kSpecular));
  EXPECT_FALSE(m.lobes.has(sc::Lobes::kDiffuse));
  EXPECT_EQ(m.specular, (sc::Color{0.9, 0.8, 0.7}));
  EXPECT_EQ(m.diffuse, sc::Color{});
}

TEST(Surface, TheBackOfAOneSidedFaceAbsorbsEverything) {
  const sc::Scene s = two_kinds();
  const sc::Response back = sc::respond(s, 0, true, 0.2, 0.3);
  EXPECT_FALSE(back.lit);
  EXPECT_TRUE(back.lobes.none());
  EXPECT_EQ(back.diffuse, sc::Color{});
  // A two-sided face responds alike on both sides.
  const sc::Response front = sc::respond(s, 1, false, 0.2, 0.3), other = sc::respond(s, 1, true, 0.2, 0.3);
  EXPECT_TRUE(other.lit);
  EXPECT_EQ(other.lobes.bits, front.lobes.bits);
  EXPECT_EQ(other.specular, front.specular);
}

TEST(Surface, TheDiffuseWeightIsTheTexturesReflectanceAtThePoint) {
  // The painted quad (Kd 0.8 0.6 0.4 times a 2 x 2 texture): the response's weight is
  // Scene::reflectance_at wherever the point lies.
  const sc::Scene s = sc::load_scene(fixture("textures/textured.obj")).scene;
  for (std::size_t t = 0; t < s.triangle_count(); ++t)
    for (const auto& [b1, b2] : {std::pair{0.1, 0.1}, {0.7, 0.2}, {0.2, 0.7}, {0.45, 0.45}}) {
      const sc::Response r = sc::respond(s, t, false, b1, b2);
      EXPECT_EQ(r.diffuse, s.reflectance_at(t, b1, b2)) << t << " " << b1 << " " << b2;
    }
}

TEST(Surface, TheKindsAreOneLobedAndOpaque) {
  // What the walks and shadow rays assert: each kind one lobe, none transmitting.
  EXPECT_TRUE(sc::one_lobe_each());
  EXPECT_FALSE(sc::some_kind_transmits());
  for (const sc::MaterialKindInfo& k : sc::kMaterialKinds) EXPECT_FALSE(sc::lobes(k.kind).none()) << k.name;
}

TEST(Surface, TheCatalogueNamesEveryKindOnce) {
  std::set<std::string> names;
  for (const sc::MaterialKindInfo& k : sc::kMaterialKinds) {
    const std::string name(sc::material_kind_name(k.kind));
    EXPECT_NE(name, "?");
    EXPECT_TRUE(names.insert(name).second) << name;
  }
  EXPECT_EQ(sc::material_kind_catalogue().size(), std::size(sc::kMaterialKinds));
  EXPECT_EQ(sc::material_kind_name(sc::MaterialKind::Mirror), "mirror");
}

}  // namespace
