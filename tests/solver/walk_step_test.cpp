// A walk's step (walk_step.hpp), by itself: what arrive() makes of each response (an escape,
// the unlit back of a one-sided face, a mirror, a pane, a diffuse landing), what bounce() does in
// each termination, and the exact power balance at every step: emitted = absorbed +
// escaped + truncated + what is still in flight.
#include "../../libsolver/src/walk_step.hpp"  // internal: the walk's step

#include <array>
#include <cstdint>

#include <gtest/gtest.h>

#include "qmcrad/scene/ray_caster.hpp"
#include "qmcrad/scene/scene.hpp"

namespace sc = qmcrad::scene;
namespace sv = qmcrad::solver;

namespace {

// Two unit triangles at z = 0 facing +z: 0 diffuse of reflectance (0.5, 0.25, 0.8), one-sided;
// 1 a mirror of reflectance (0.9, 0.6, 0.3).
sc::Scene floor_and_mirror() {
  sc::SceneDescription d;
  d.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 0, 0}, {3, 0, 0}, {2, 1, 0}};
  d.triangles = {{0, 1, 2}, {3, 4, 5}};
  d.materials = {{"floor", sc::MaterialKind::Diffuse, {0.5, 0.25, 0.8}, {}},
                 {"mirror", sc::MaterialKind::Mirror, {0.9, 0.6, 0.3}, {}}};
  d.triangle_material = {0, 1};
  return sc::Scene(std::move(d));
}

sc::Hit hit_on(std::uint32_t t, bool back, sc::Vec3 point) {
  sc::Hit h;
  h.triangle = t;
  h.t = 1;
  h.point = point;
  h.normal = {0, 0, 1};
  h.back_face = back;
  h.u = 0.25;
  h.v = 0.25;
  return h;
}

// A particle coming down at (x, y) with power p, emitted (and counted) by start().
sv::detail::Particle falling(const sv::detail::WalkStep& step, sc::Vec3 from, const std::array<std::uint64_t, 3>& p,
                             sv::Tallies& out) {
  sv::detail::Emission e;
  e.p = from;
  e.n = {0, 0, -1};
  e.d = {0.6, 0, -0.8};
  e.cosine = false;
  sv::detail::Particle w{};
  step.start(w, e, p, out);
  return w;
}

// emitted = absorbed + escaped + truncated + in flight, per channel, exactly.
void expect_balance(const sv::Tallies& t, const std::array<std::uint64_t, 3>& in_flight) {
  for (std::size_t c = 0; c < 3; ++c) {
    sv::Tally sum = t.absorbed[c] + t.escaped[c];
    sum += t.truncated[c];
    sum += in_flight[c];
    EXPECT_EQ(sum, t.emitted[c]) << "channel " << c;
  }
}

constexpr std::array<std::uint64_t, 3> kPower{1000000, 2000000, 3000000};

// The choice a surface of one lobe must not ask for.
double no_choice() {
  ADD_FAILURE() << "arrive() asked for a choice on a surface of one lobe";
  return 0.5;
}

TEST(WalkStep, AnEscapeAndAnUnlitBackEndTheWalkCounted) {
  const sc::Scene s = floor_and_mirror();
  const sv::WalkOptions o;
  const sv::detail::WalkStep step(s, o);
  sv::Tallies t;
  sv::detail::Particle w = falling(step, {0.2, 0.2, 1}, kPower, t);
  EXPECT_EQ(step.arrive(w, sc::Hit{}, t, no_choice), sv::detail::WalkStep::Arrival::Ended);  // no hit
  EXPECT_EQ(t.escaped[0], sv::Tally(kPower[0]));
  w = falling(step, {0.2, 0.2, -1}, kPower, t);
  EXPECT_EQ(step.arrive(w, hit_on(0, true, {0.2, 0.2, 0}), t, no_choice), sv::detail::WalkStep::Arrival::Ended);
  EXPECT_EQ(t.back_face_hits, 1u);
  EXPECT_EQ(t.absorbed[2], sv::Tally(kPower[2]));
  EXPECT_EQ(t.rays, 2u);
  EXPECT_EQ(t.paths, 2u);
  expect_balance(t, {0, 0, 0});
}

TEST(WalkStep, AMirrorReflectsWithItsReflectanceAndAbsorbsTheRest) {
  const sc::Scene s = floor_and_mirror();
  const sv::WalkOptions o;
  const sv::detail::WalkStep step(s, o);
  sv::Tallies t;
  sv::detail::Particle w = falling(step, {2.2, 0.2, 1}, kPower, t);
  ASSERT_EQ(step.arrive(w, hit_on(1, false, {2.2, 0.2, 0}), t, no_choice), sv::detail::WalkStep::Arrival::Onward);
  EXPECT_EQ(w.power, (std::array<std::uint64_t, 3>{900000, 1200000, 900000}));
  EXPECT_EQ(w.d, (sc::Vec3{0.6, 0, 0.8}));  // reflected about the face normal
  EXPECT_EQ(w.segment, 1u);
  EXPECT_EQ(w.triangle, 1u);
  expect_balance(t, w.power);
}

// A pane of transmittance (0.8, 0.6, 0.4) at z = 0 (one-sided: a pane answers on both sides).
sc::Scene pane() {
  sc::SceneDescription d;
  d.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  d.triangles = {{0, 1, 2}};
  sc::Material glass{"glass", sc::MaterialKind::Glass, {}, {}};
  glass.transmittance = {0.8, 0.6, 0.4};
  d.materials = {glass};
  d.triangle_material = {0};
  return sc::Scene(std::move(d));
}

TEST(WalkStep, APaneReflectsTransmitsOrAbsorbsByItsWeightsExactly) {
  const sc::Scene s = pane();
  const sv::WalkOptions o;
  const sv::detail::WalkStep step(s, o);
  // The weights at the particle's cosine 0.8 (the same from either side).
  const sc::PaneWeights pw = sc::pane(s.materials()[0], 0.8);
  const double pr = pw.reflected.max(), pt = pw.transmitted.max();
  ASSERT_LE(pr + pt, 1.0);
  const double R[3] = {pw.reflected.r, pw.reflected.g, pw.reflected.b};
  const double T[3] = {pw.transmitted.r, pw.transmitted.g, pw.transmitted.b};
  // Reflected below pr, transmitted below pr + pt, else absorbed: the lobe kept carries
  // its weight over its probability (so the expectation is R, resp. T, times the power),
  // rounded to the unit (the power is an integer: 1 unit of tolerance).
  for (const bool back : {false, true})
    for (const double u : {0.0, 0.5 * pr, 0.999 * pr, pr, pr + 0.5 * pt, pr + 0.999 * pt, pr + pt, 0.999}) {
      sv::Tallies t;
      sv::detail::Particle w = falling(step, {0.2, 0.2, back ? -1.0 : 1.0}, kPower, t);
      if (back) w.d = {0.6, 0, 0.8};
      const sc::Vec3 before = w.d;
      const auto a = step.arrive(w, hit_on(0, back, {0.2, 0.2, 0}), t, [&] { return u; });
      if (u >= pr + pt) {
        EXPECT_EQ(a, sv::detail::WalkStep::Arrival::Ended) << u;
        expect_balance(t, {0, 0, 0});
        continue;
      }
      ASSERT_EQ(a, sv::detail::WalkStep::Arrival::Onward) << u;
      const bool reflected = u < pr;
      const sc::Vec3 expected = reflected ? sc::Vec3{before.x, before.y, -before.z} : before;
      EXPECT_EQ(w.d, expected) << u;
      for (std::size_t c = 0; c < 3; ++c) {
        const double p = static_cast<double>(kPower[c]);
        EXPECT_NEAR(static_cast<double>(w.power[c]), reflected ? p * R[c] / pr : p * T[c] / pt, 1.0) << u << " channel " << c;
        EXPECT_LE(w.power[c], kPower[c]);  // never grows
      }
      expect_balance(t, w.power);
    }
}

TEST(WalkStep, ADiffuseLandingGivesItsReflectanceAndBouncesByTheTermination) {
  const sc::Scene s = floor_and_mirror();
  const sc::Color rho_floor{0.5, 0.25, 0.8};
  for (const sv::Termination kind : {sv::Termination::Truncated, sv::Termination::Roulette, sv::Termination::Hybrid}) {
    sv::WalkOptions o;
    o.termination = kind;
    const sv::detail::WalkStep step(s, o);
    sv::Tallies t;
    sv::detail::Particle w = falling(step, {0.2, 0.2, 1}, kPower, t);
    sc::Color rho;
    ASSERT_EQ(step.arrive(w, hit_on(0, false, {0.2, 0.2, 0}), t, no_choice, &rho), sv::detail::WalkStep::Arrival::Diffuse);
    EXPECT_EQ(rho, rho_floor);
    EXPECT_EQ(step.reflectance(w), rho);  // what a later bounce reads: the same
    EXPECT_EQ(w.n, (sc::Vec3{0, 0, 1}));
    // The caller deposits what arrived; a bounce then goes on or ends.
    double u = 0.3;
    const bool on = step.bounce(w, rho, u, t);
    switch (kind) {
      case sv::Termination::Truncated:  // power times rho, always on
        ASSERT_TRUE(on);
        EXPECT_EQ(w.power, (std::array<std::uint64_t, 3>{500000, 500000, 2400000}));
        break;
      case sv::Termination::Roulette:  // u < max rho = 0.8: on, power times rho / 0.8, u rescaled
        ASSERT_TRUE(on);
        EXPECT_EQ(w.power, (std::array<std::uint64_t, 3>{625000, 625000, 3000000}));
        EXPECT_DOUBLE_EQ(u, 0.3 / 0.8);
        break;
      case sv::Termination::Hybrid:  // above the window: as truncated
        ASSERT_TRUE(on);
        EXPECT_EQ(w.power, (std::array<std::uint64_t, 3>{500000, 500000, 2400000}));
        break;
      case sv::Termination::Discrete: break;
    }
    expect_balance(t, w.power);
    // Roulette past q ends the walk, absorbed.
    if (kind == sv::Termination::Roulette) {
      double late = 0.9;
      sv::detail::Particle again = falling(step, {0.2, 0.2, 1}, kPower, t);
      ASSERT_EQ(step.arrive(again, hit_on(0, false, {0.2, 0.2, 0}), t, no_choice, &rho), sv::detail::WalkStep::Arrival::Diffuse);
      EXPECT_FALSE(step.bounce(again, rho, late, t));
      expect_balance(t, w.power);
    }
  }
}

TEST(WalkStep, TheLastSegmentIsTruncated) {
  const sc::Scene s = floor_and_mirror();
  sv::WalkOptions o;
  o.bounces = 0;  // one segment: the light's
  const sv::detail::WalkStep step(s, o);
  sv::Tallies t;
  sv::detail::Particle w = falling(step, {0.2, 0.2, 1}, kPower, t);
  sc::Color rho;
  ASSERT_EQ(step.arrive(w, hit_on(0, false, {0.2, 0.2, 0}), t, no_choice, &rho), sv::detail::WalkStep::Arrival::Diffuse);
  EXPECT_TRUE(step.capped(w, t));
  EXPECT_EQ(t.truncated[1], sv::Tally(kPower[1]));
  expect_balance(t, {0, 0, 0});
  // A mirror's reflection past the cap is truncated too.
  sv::detail::Particle m = falling(step, {2.2, 0.2, 1}, kPower, t);
  EXPECT_EQ(step.arrive(m, hit_on(1, false, {2.2, 0.2, 0}), t, no_choice), sv::detail::WalkStep::Arrival::Ended);
  expect_balance(t, {0, 0, 0});
}

}  // namespace
