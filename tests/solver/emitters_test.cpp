// The emitter interface (libsolver/src/emitters/) and the light rules (light_choice.hpp),
// against what each promises: a particle starts on its emitter, on the side chosen; the
// incident samples average to the exact unoccluded contribution; every rule's weights make
// its choice unbiased, and pmf() is the frequency of its picks.

#include "../../libsolver/src/emitters/emitters.hpp"  // internal: the emitter interface

#include <cmath>
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "qmcrad/solver/render.hpp"

#include "../../libsolver/src/light_choice.hpp"  // internal: the light rules
#include "emitter_helpers.hpp"
#include "helpers.hpp"

namespace sc = qmcrad::scene;
namespace sv = qmcrad::solver;
using qmcrad::test::data_scene;

namespace {

// One emissive triangle in the plane z = 0 (normal +z), two-sided or not.
sc::Scene one_light(bool two_sided) {
  sc::SceneDescription s_d;
  s_d.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  s_d.triangles = {{0, 1, 2}};
  sc::Material m;
  m.emission = {1, 2, 3};
  s_d.materials = {m};
  s_d.triangle_material = {0};
  s_d.two_sided = {static_cast<std::uint8_t>(two_sided ? 1 : 0)};
  sc::Scene s(std::move(s_d));
  return s;
}

}  // namespace

TEST(Emitters, AParticleStartsOnItsLightOnTheSideChosen) {
  for (const bool two : {false, true}) {
    const sc::Scene s = one_light(two);
    const sv::detail::Emitters e(s);
    ASSERT_EQ(e.size(), 1u);
    EXPECT_EQ(e.ref(0).two_sided, two);
    EXPECT_EQ(e.power(0).r, (two ? 2 : 1) * s.light_power()[0].r);
    int back = 0;
    for (int i = 0; i < 1000; ++i) {
      const double u0 = (i + 0.5) / 1000, u1 = std::fmod(0.618034 * i, 1.0);
      const sv::detail::Emission em = e.emit(e.ref(0), u0, u1, 0.5, 0.5);
      EXPECT_EQ(em.triangle, 0u);
      EXPECT_TRUE(em.cosine);
      EXPECT_NEAR(em.p.z, 0, 1e-15);
      EXPECT_GE(em.p.x, 0);
      EXPECT_GE(em.p.y, 0);
      EXPECT_LE(em.p.x + em.p.y, 1 + 1e-15);
      back += em.n.z < 0 ? 1 : 0;
      EXPECT_EQ(std::abs(em.n.z), 1);
    }
    EXPECT_EQ(back, two ? 500 : 0);  // the remainder's upper half picks the back
  }
}

TEST(Emitters, IncidentSamplesAverageToTheUnoccludedContribution) {
  const sc::Scene s = one_light(false);
  const sv::detail::Emitters e(s);
  // Near (a large solid angle, sampled by solid angle) and far (Omega < 1e-7: by area),
  // facing the light and tilted; a point behind a one-sided light sees nothing.
  struct Case {
    sc::Vec3 x, n;
  };
  const sc::Vec3 down{0, 0, -1}, tilted = sv::detail::normalized(sc::Vec3{1, 0, -1});
  for (const Case c : {Case{{0.3, 0.3, 0.5}, down}, Case{{0.1, 0.2, 0.05}, tilted}, Case{{0.3, 0.3, 3000}, down}}) {
    ASSERT_TRUE(e.illuminates(0, c.x));
    const double exact = e.unoccluded(0, c.x, c.n);
    ASSERT_GT(exact, 0);
    // 2^16 samples: the estimator's relative spread is below 1 here, so the mean is within
    // about 0.4% (1 sigma); 2% is 5 sigma.
    EXPECT_NEAR(qmcrad::test::mean_incident(e, 0, c.x, c.n, 1 << 16) / exact, 1, 0.02) << c.x.z;
  }
  EXPECT_FALSE(e.illuminates(0, {0.3, 0.3, -1}));
  EXPECT_FALSE(e.incident(e.view(0, {0.3, 0.3, -1}, {0, 0, 1}), {0.3, 0.3, -1}, 0.5, 0.5, 1e-9).valid);
}

// Over many eye samples at one shading point: per emitter, the mean of (1 / N) x the sum
// over the picks of weight x points on it is 1 (each rule's weights undo its choice), and
// the share of the light samples that pick it is pmf().
TEST(LightRules, EveryRuleIsUnbiasedAndItsPmfIsItsFrequency) {
  for (const char* name : {"office", "living-room"}) {
    const sc::Scene s = data_scene(name);
    const sv::detail::Emitters e(s);
    // A point below the room's lights, facing up (every light is above it).
    const sc::Vec3 x = s.bounds().centre() + sc::Vec3{0, -0.45 * (s.bounds().hi.y - s.bounds().lo.y), 0}, n{0, 1, 0};
    for (const sv::LightChoice choice :
         {sv::LightChoice::All, sv::LightChoice::Stratified, sv::LightChoice::Local, sv::LightChoice::Permutation}) {
      for (const std::uint32_t spp : {1u, 4u, 64u}) {
        sv::RenderOptions o;
        o.spp = spp;
        o.light_samples = 2;
        o.light_choice = choice;
        o.seed = 5;
        const auto rule = sv::detail::make_light_rule(e, o, spp);
        sv::detail::LightScratch scratch;
        sv::detail::LightPicks picks;
        std::vector<double> mean(e.size(), 0), picked(e.size(), 0);
        const std::uint64_t pixels = 16384 / spp;
        for (std::uint64_t p = 0; p < pixels; ++p) {
          rule->begin_pixel(p, scratch);
          for (std::uint32_t j = 0; j < spp; ++j) {
            rule->sample({x, n, p, j, scratch}, picks);
            for (const auto& pick : picks.picks) {
              mean[pick.emitter] += pick.weight * pick.count / o.light_samples;
              picked[pick.emitter] += static_cast<double>(pick.count) / o.light_samples;
            }
          }
        }
        const double samples = static_cast<double>(pixels * spp);
        for (std::uint32_t k = 0; k < e.size(); ++k) {
          const double pmf = rule->pmf({x, n, 0, 0, scratch}, k);
          ASSERT_GT(pmf, 0) << name << " " << sv::light_choice_name(choice) << " emitter " << k;
          // 16384 eye samples x 2 light samples: a choice of probability p is made about
          // 32768 p times; its relative spread is about 1 / sqrt(32768 p) (5 sigma below).
          const double tolerance = std::min(0.5, 5 / std::sqrt(32768 * pmf));
          EXPECT_NEAR(mean[k] / samples, 1, tolerance)
              << name << " " << sv::light_choice_name(choice) << " spp " << spp << " emitter " << k;
          EXPECT_NEAR(picked[k] / samples / pmf, 1, tolerance)
              << name << " " << sv::light_choice_name(choice) << " spp " << spp << " emitter " << k;
        }
      }
    }
  }
}

// The tools' list gives what each emitter sends in expectation: a CIE sky's particles are
// drawn from a bound of its luminance and weighted down, so its flux is pi R^2 times the
// integral of L over the sky (here by 2000 x 4000 midpoints in zenith angle and azimuth;
// the list's, the 256 x 128 cells of the sampling table: measured 1.2e-6 apart, 1e-4
// allowed), below the power the power table chooses it by (measured 3.4% above).
TEST(Emitters, TheListGivesACieSkysFluxNotItsBound) {
  sc::SceneDescription d;
  d.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  d.triangles = {{0, 1, 2}};
  d.triangle_material = {0};
  d.materials = {sc::Material{}};
  sc::Light l;
  l.kind = sc::Light::Kind::Sky;
  l.name = "sky";
  l.sky_model = sc::Light::SkyModel::Cie;
  l.cie_type = 12;
  l.direction = {0, 0, 1};
  l.sun = {std::sin(0.7), 0, std::cos(0.7)};
  l.irradiance = {100, 90, 80};
  d.light_sources = {l};
  const sc::Scene s(std::move(d));
  const std::vector<sv::LightSummary> list = sv::light_summary(s);
  ASSERT_EQ(list.size(), 1u);
  constexpr int nz = 2000, na = 4000;
  double integral = 0;
  for (int i = 0; i < nz; ++i) {
    const double z = (i + 0.5) / nz * M_PI / 2;
    for (int j = 0; j < na; ++j) {
      const double a = 2 * M_PI * (j + 0.5) / na;
      integral += sc::sky_radiance(s.light_sources()[0], {std::sin(z) * std::cos(a), std::sin(z) * std::sin(a), std::cos(z)}).g *
                  std::sin(z);
    }
  }
  integral *= (M_PI / 2 / nz) * (2 * M_PI / na);
  const double R = 0.5 * s.bounds().diagonal();
  EXPECT_NEAR(list[0].flux.g / (M_PI * R * R * integral), 1, 1e-4);
  EXPECT_NEAR(list[0].flux.b / list[0].flux.r, 0.8, 1e-12);  // the sky's colour
  const sv::detail::Emitters e(s);
  EXPECT_GT(e.power(0).g, 1.01 * list[0].flux.g);
}
