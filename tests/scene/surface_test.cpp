// A surface's response (surface.hpp): which lobes each kind has, their weights at a point
// (a texture's reflectance where it is textured), the unlit back, and the kind catalogue.
#include "qmcrad/scene/surface.hpp"

#include <cmath>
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

TEST(Surface, OnlyGlassHasTwoLobesAndTransmits) {
  // What the walks and shadow rays check: a pane reflects and transmits; the others one lobe.
  EXPECT_FALSE(sc::one_lobe_each());
  EXPECT_TRUE(sc::some_kind_transmits());
  for (const sc::MaterialKindInfo& k : sc::kMaterialKinds) {
    EXPECT_FALSE(sc::lobes(k.kind).none()) << k.name;
    EXPECT_EQ(sc::lobes(k.kind).has(sc::Lobes::kTransmission), k.kind == sc::MaterialKind::Glass) << k.name;
  }
}

sc::Material glass(sc::Color tn, double n = 1.52) {
  sc::Material m{"pane", sc::MaterialKind::Glass, {}, {}};
  m.transmittance = tn;
  m.ior = n;
  return m;
}

// The pane's weights summed ray by ray, independently of pane()'s closed forms: Snell's
// law for the angle inside, Fresnel's amplitude equations per polarisation, and the beam
// bouncing between the faces (each pass keeps d) summed term by term until it is gone.
sc::Color series(double tn_crossing, double n, double mu, bool reflected) {
  const double sin_t = std::sqrt(1 - mu * mu) / n, cos_t = std::sqrt(1 - sin_t * sin_t);
  const double rs = std::pow((mu - n * cos_t) / (mu + n * cos_t), 2), rp = std::pow((cos_t - n * mu) / (cos_t + n * mu), 2);
  const double d = std::pow(tn_crossing, 1 / cos_t);
  double out = 0;
  for (const double r : {rs, rp}) {
    double beam = (1 - r) * d, sum = reflected ? r : 0;  // into the pane, across it once
    for (int k = 0; k < 400 && beam > 1e-18; ++k) {
      sum += (1 - r) * beam * (reflected ? (k % 2 == 1) : (k % 2 == 0));  // out of the far face (even), the near (odd)
      beam *= r * d;                                                      // reflected inside, across again
    }
    out += 0.5 * sum;
  }
  return {out, out, out};
}

TEST(Surface, APaneTransmitsItsTransmittanceAtNormalIncidenceAndLessAtGrazing) {
  // Clear float glass: Tn 0.88 at n 1.52. At mu = 1 T is Tn to rounding (pane_crossing
  // inverts the normal equation); a lossless pane reflects 2 r0 / (1 + r0) there.
  EXPECT_NEAR(sc::pane(glass({0.88, 0.88, 0.88}), 1).transmitted.r, 0.88, 1e-12);
  const double r0 = std::pow(0.52 / 2.52, 2);
  EXPECT_NEAR(sc::pane(glass({sc::pane_limit(1.52), 1, 1}, 1.52), 1).reflected.r, 2 * r0 / (1 + r0), 1e-12);
  // Radiance's transmissivity formula for n = 1.52. Its constants carry 10 digits, and its
  // numerator is a difference of two near 0.9: the last digits' rounding (1e-10) over
  // 0.0036 tn is its error.
  for (const double tn : {0.05, 0.4, 0.7, 0.88, 0.9})
    EXPECT_NEAR(sc::pane_crossing(tn, 1.52),
                (std::sqrt(0.8402528435 + 0.0072522239 * tn * tn) - 0.9166530661) / 0.0036261119 / tn,
                1e-10 / (0.0036261119 * tn))
        << tn;
  // The ray-by-ray sum at every angle, to 1e-12 (a series of 400 terms of ratio r d < 0.9).
  for (const double n : {1.0, 1.33, 1.52, 2.4})
    for (const double tn : {0.0, 0.3, 0.88 * sc::pane_limit(n) / sc::pane_limit(1.52), sc::pane_limit(n)})
      for (const double mu : {1.0, 0.8, 0.5, 0.2, 0.05}) {
        const sc::PaneWeights p = sc::pane(glass({tn, tn, tn}, n), mu);
        const double t = sc::pane_crossing(tn, n);
        EXPECT_NEAR(p.transmitted.r, series(t, n, mu, false).r, 1e-12) << n << " " << tn << " " << mu;
        EXPECT_NEAR(p.reflected.r, series(t, n, mu, true).r, 1e-12) << n << " " << tn << " " << mu;
      }
  // Less at grazing: 0.88 falls monotonically to 0 as mu goes to 0.
  double last = 1;
  for (const double mu : {1.0, 0.9, 0.7, 0.5, 0.3, 0.1, 0.01}) {
    const double t = sc::pane(glass({0.88, 0.88, 0.88}), mu).transmitted.r;
    EXPECT_LT(t, last) << mu;
    last = t;
  }
  EXPECT_LT(last, 0.05);
}

TEST(Surface, ALosslessPaneReflectsWhatItDoesNotTransmit) {
  // Energy: with no absorption R + T = 1 at every angle (the closed forms' algebra, to
  // rounding); with absorption R + T < 1; and R, T both peak in the same channel.
  for (const double n : {1.2, 1.52, 3.0})
    for (const double mu : {1.0, 0.6, 0.2, 0.01}) {
      const double lim = sc::pane_limit(n);
      const sc::PaneWeights p = sc::pane(glass({lim, 0.5 * lim, 0.1 * lim}, n), mu);
      EXPECT_NEAR(p.reflected.r + p.transmitted.r, 1.0, 1e-12) << n << " " << mu;
      EXPECT_LT(p.reflected.g + p.transmitted.g, 1.0);
      EXPECT_GE(p.reflected.r, p.reflected.g);
      EXPECT_GE(p.reflected.g, p.reflected.b);
      EXPECT_GE(p.transmitted.g, p.transmitted.b);
    }
}

TEST(Surface, APaneRespondsOnBothSidesAlike) {
  sc::SceneDescription d;
  d.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  d.triangles = {{0, 1, 2}};
  d.materials = {glass({0.8, 0.7, 0.6})};
  d.triangle_material = {0};
  d.two_sided = {0};  // one-sided: a pane answers on both sides anyway
  const sc::Scene s(std::move(d));
  // Arriving at cosine 0.7 to the face (z up), from above and from below.
  const double side = std::sqrt(1 - 0.7 * 0.7);
  const sc::Response front = sc::respond(s, 0, false, 0.2, 0.3, {side, 0, -0.7}),
                     back = sc::respond(s, 0, true, 0.2, 0.3, {side, 0, 0.7});
  EXPECT_TRUE(front.lit && back.lit);
  EXPECT_EQ(front.transmitted, back.transmitted);
  EXPECT_EQ(front.specular, back.specular);
  EXPECT_EQ(front.transmitted, sc::pane(s.materials()[0], 0.7).transmitted);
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
