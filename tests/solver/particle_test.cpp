// The particle pass against what is known exactly: the truncated series in a closed
// furnace, per channel; energy bookkeeping; a one-bounce form factor; determinism.

#include "qmcrad/solver/particle.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include <gtest/gtest.h>

#include "qmcrad/qmc/error.hpp"
#include "qmcrad/scene/import.hpp"
#include "qmcrad/solver/export.hpp"
#include "qmcrad/solver/metrics.hpp"
#include "qmcrad/solver/solution.hpp"
#include "qmcrad/solver/solution_file.hpp"
#include "qmcrad/solver/walk.hpp"

#include "../../libsolver/src/power_table.hpp"  // internal: the choice among emitters
#include "helpers.hpp"

namespace sc = qmcrad::scene;
namespace sv = qmcrad::solver;
namespace qmc = qmcrad::qmc;
using qmcrad::test::data_scene;
using qmcrad::test::mean_radiance;
using qmcrad::test::solve;
using qmcrad::test::truncated_series;

namespace {

// Quantisation: every deposit is rounded to 2^-60 of a path's power, so a mean over
// 10^5 paths x 100 deposits is off by less than 10^7 x 2^-61 ~ 5e-12 relative.
constexpr double kQuantisation = 1e-11;

}  // namespace

TEST(Particle, TheLightGuidePicksWhatABinarySearchPicks) {
  // Lights of powers spread over 10 decades, some dark (the last too), a few equal: the
  // guide table's answer against std::upper_bound on the same cdf, for random u and u at
  // every cdf step.
  // Each triangle a material of its own, its emission scaled: powers over 10 decades, a
  // few equal, and some (the last too) at 1e-320, a subnormal whose weight leaves the
  // cdf's sum where it was: an empty interval, as powers that underflowed give.
  sc::SceneDescription d = qmcrad::test::data_scene("living-room").description();
  sc::make_analytic(d, {0.5, 0.5, 0.5}, {0.5, 0.5, 0.5});
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u01(0, 1);
  for (std::size_t t = 0; t < d.triangles.size(); ++t) {
    const double f = t % 17 == 0 || t + 1 == d.triangles.size() ? 1e-320 : t % 5 == 0 ? 1.0 : std::pow(10.0, -10 * u01(rng));
    sc::Material m = d.materials[d.triangle_material[t]];
    m.name += " " + std::to_string(t);
    m.emission = f * m.emission;
    d.triangle_material[t] = static_cast<std::uint32_t>(d.materials.size());
    d.materials.push_back(m);
  }
  const sc::Scene s(std::move(d));
  ASSERT_EQ(s.lights().size(), s.triangle_count());
  const sv::detail::PowerTable lights(s);
  const sc::Color total = lights.total_power();
  std::vector<double> cdf;
  double sum = 0;
  for (const auto& p : s.light_power()) cdf.push_back(sum += p.r / total.r + p.g / total.g + p.b / total.b);
  std::vector<double> us{0.0, std::nextafter(1.0, 0.0)};
  for (int k = 0; k < 100000; ++k) us.push_back(u01(rng));
  for (const double c : cdf) us.push_back(std::min(c / sum, std::nextafter(1.0, 0.0)));
  for (const double u : us) {
    const double x = u * cdf.back();
    auto k = static_cast<std::size_t>(std::upper_bound(cdf.begin(), cdf.end(), x) - cdf.begin());
    k = std::min(k, cdf.size() - 1);
    while (k > 0 && !(cdf[k] > cdf[k - 1])) --k;  // the one rule (cumulative_table.hpp): never an empty interval
    ASSERT_EQ(lights.pick(u).emitter, k) << "u = " << u;
    ASSERT_EQ(lights.pick(u).ref.index, s.lights()[k]) << "u = " << u;
  }
}

TEST(Particle, TruncatedFurnaceIsExactOnAverage) {
  // In a closed furnace each path deposits sum_{j<=M} rho^j of its power, wherever it
  // goes: the area-weighted mean radiance is L0 sum_{j<=M+1} rho^j exactly, for any
  // sequence. (M = 2, rho = L0 = 1/2: 0.9375.)
  sc::Scene cube = data_scene("cube");
  sc::make_analytic(cube, {0.5, 0.5, 0.5}, {0.5, 0.5, 0.5});
  for (const auto kind : {qmc::SequenceKind::Sobol, qmc::SequenceKind::Halton, qmc::SequenceKind::Lcg, qmc::SequenceKind::Random})
    for (std::uint32_t m : {0u, 2u, 9u}) {
      const auto sol = solve(cube, kind, 20000, m);
      const sc::Color mean = mean_radiance(cube, sol);
      EXPECT_NEAR(mean.r, truncated_series(0.5, 0.5, m), kQuantisation) << qmc::sequence_info(kind).name << " M=" << m;
      EXPECT_EQ(sol.tallies.back_face_hits, 0u);
    }
  EXPECT_NEAR(truncated_series(0.5, 0.5, 2), 0.9375, 1e-15);
}

TEST(Particle, AnalyticCubeAtAMillionPathsIsWithinTheStatedBound) {
  // The paper's test at N = 10^6 (M = 29): Sobol gives Delta sigma = 1.7e-7 here (Halton
  // 9e-8, LCG 1.6e-6); the bound 1e-6 leaves a factor of 6. (The paper reports 3.5e-3 at
  // 10^5.) Not one of the 3e7 rays may be lost at an edge or corner: every path runs its
  // M + 1 segments and no particle ends on a back face.
  sc::Scene cube = data_scene("cube");
  sc::make_analytic(cube, {0.5, 0.5, 0.5}, {0.5, 0.5, 0.5});
  const auto sol = solve(cube, qmc::SequenceKind::Sobol, 1000000, 29);
  double dsigma = 0;
  for (std::size_t t = 0; t < cube.triangle_count(); ++t) {
    const double d = sol.emitted[t].r + sol.reflected[t].r - 1;
    dsigma += d * d / static_cast<double>(cube.triangle_count());
  }
  EXPECT_LT(dsigma, 1e-6);
  EXPECT_EQ(sol.tallies.rays, 30000000u);
  EXPECT_EQ(sol.tallies.back_face_hits, 0u);
}

TEST(Particle, RgbFurnacePerChannel) {
  sc::Scene office = data_scene("office");
  const sc::Color rho{0.2, 0.5, 0.8}, l0{0.5, 0.5, 0.5};
  sc::make_analytic(office, rho, l0);
  const std::uint32_t m = sv::default_bounces(0.8, 1e-9);  // truncation bias below 1e-9
  const auto sol = solve(office, qmc::SequenceKind::SobolOwen, 20000, m, 2, sv::Termination::Truncated, 3);
  const sc::Color mean = mean_radiance(office, sol);
  EXPECT_NEAR(mean.r, truncated_series(0.2, 0.5, m), kQuantisation);
  EXPECT_NEAR(mean.g, truncated_series(0.5, 0.5, m), kQuantisation);
  EXPECT_NEAR(mean.b, truncated_series(0.8, 0.5, m), 1e-9);
  EXPECT_NEAR(mean.r, 0.5 / 0.8, 1e-9);
  EXPECT_NEAR(mean.b, 0.5 / 0.2, 1e-8);  // 2.5 (1 - 0.8^(M+2)) with 0.8^(M+2) < 1e-9
}

TEST(Particle, FurnaceConvergesPerTriangleForEverySequence) {
  // Delta sigma (the paper's error over the K triangles) falls as N grows. The
  // teapot-box (two-sided teapot in a closed box) and the office, at 10^3 and 10^5.
  for (const char* name : {"teapot-box", "office"}) {
    sc::Scene s = data_scene(name);
    sc::make_analytic(s, {0.5, 0.5, 0.5}, {0.5, 0.5, 0.5});
    for (const auto kind : {qmc::SequenceKind::Sobol, qmc::SequenceKind::Halton, qmc::SequenceKind::Faure, qmc::SequenceKind::Lcg,
                            qmc::SequenceKind::Random}) {
      double err[2];
      int k = 0;
      for (std::uint64_t n : {1000u, 100000u}) {
        const auto sol = solve(s, kind, n, 29);
        double sum = 0;
        for (std::size_t t = 0; t < s.triangle_count(); ++t) {
          const double l = sol.emitted[t].r + sol.reflected[t].r;
          sum += (l - 1) * (l - 1);
        }
        err[k++] = sum / static_cast<double>(s.triangle_count());
      }
      EXPECT_LT(err[1], err[0] / 20) << name << " " << qmc::sequence_info(kind).name;  // ~1/N: 100x fewer paths
    }
  }
}

TEST(Particle, HybridAndDiscreteWalksAreUnbiasedAndExact) {
  // The furnace cube in colour, rho = (0.9, 0.5, 0.2): exact L_c = 0.5 / (1 - rho_c) =
  // (5, 1, 0.625). The hybrid walk attenuates all three channels while its largest is above
  // the window, then plays roulette on the largest and rescales all three: each channel's
  // expectation is kept. The discrete walk restarts on the triangle hit, which in the
  // furnace changes nothing in expectation. 2^17 Owen-scrambled Sobol paths of up to
  // default_bounces(0.9) = 64 bounces; the means' relative spread is about 1/sqrt(N x
  // deposits) ~ 3e-3 for the 0.9 channel; 1.5e-2 is beyond four standard deviations.
  sc::Scene cube = data_scene("cube");
  const sc::Color rho{0.9, 0.5, 0.2};
  sc::make_analytic(cube, rho, {0.5, 0.5, 0.5});
  const std::uint32_t m = sv::default_bounces(0.9);
  for (const auto t : {sv::Termination::Hybrid, sv::Termination::Discrete}) {
    const auto sol = solve(cube, qmc::SequenceKind::SobolOwen, 1 << 17, m, 2, t, 3);
    const sc::Color mean = mean_radiance(cube, sol);
    EXPECT_NEAR(mean.r / 5.0, 1, 1.5e-2) << sv::termination_name(t);
    EXPECT_NEAR(mean.g / 1.0, 1, 1.5e-2) << sv::termination_name(t);
    EXPECT_NEAR(mean.b / 0.625, 1, 1.5e-2) << sv::termination_name(t);
    // Power is accounted exactly: what was emitted is absorbed (with the survivors'
    // gains taken off), escaped or cut by the truncation, to the unit.
    for (std::size_t c = 0; c < 3; ++c)
      EXPECT_TRUE(sol.tallies.emitted[c] == sol.tallies.absorbed[c] + sol.tallies.escaped[c] + sol.tallies.truncated[c]);
    // Any thread count gives the same integers.
    const auto one = solve(cube, qmc::SequenceKind::SobolOwen, 1 << 12, m, 1, t, 3);
    const auto three = solve(cube, qmc::SequenceKind::SobolOwen, 1 << 12, m, 3, t, 3);
    EXPECT_TRUE(one.tallies == three.tallies) << sv::termination_name(t);
  }
  // The hybrid walk casts fewer rays than the truncated one and more than roulette's:
  // with the window at 0.3 of the start, at rho_max = 0.9 it attenuates for
  // ln 0.3 / ln 0.9 = 11.4 bounces (12 segments), then plays roulette (10 more expected).
  const auto hybrid = solve(cube, qmc::SequenceKind::Sobol, 4096, m, 2, sv::Termination::Hybrid);
  const auto roulette = solve(cube, qmc::SequenceKind::Sobol, 4096, m, 2, sv::Termination::Roulette);
  const double per_path = static_cast<double>(hybrid.tallies.rays) / 4096;
  EXPECT_GT(per_path, static_cast<double>(roulette.tallies.rays) / 4096);
  EXPECT_LT(per_path, m + 1.0);
  EXPECT_NEAR(per_path, 12 + 10, 2);
}

TEST(Particle, ADiscreteWalkStartsAgainOnTheElementHit) {
  // On an element mesh the discrete walk's new start is uniform on the element hit; in the
  // furnace every element's L is still 1 (each one's incoming power is its share of the
  // whole), within QMC noise: 2^17 paths over 192 elements, about 1400 deposits each, a
  // relative spread near 3%; 0.12 is four of them.
  sc::Scene cube = data_scene("cube");
  sc::make_analytic(cube, {0.5, 0.5, 0.5}, {0.5, 0.5, 0.5});
  const sc::RayCaster caster(cube);
  const sv::ElementMesh mesh = sv::ElementMesh::uniform(cube.triangle_count(), 2);
  const sv::ParticlePass pass(cube, caster, &mesh);
  const std::uint32_t m = sv::default_bounces(0.5);
  const qmc::Sequence seq = sv::walk_sequence("sobol-owen", sv::walk_dimensions(m, true), 1, 1 << 17);
  EXPECT_EQ(seq.dims(), 4 * m + 4);
  sv::Tallies t;
  pass.trace(seq, {m, sv::Termination::Discrete}, 0, 1 << 17, 2, t);
  EXPECT_EQ(t.escaped[0], 0u);
  // Incoming power per unit area is the same on every element: L_A = rho E / (pi A) = 1/2.
  double total = 0;
  for (const auto& e : t.incoming) total += static_cast<double>(e[0]);
  for (std::size_t e = 0; e < mesh.size(); ++e) EXPECT_NEAR(static_cast<double>(t.incoming[e][0]) / total * 192, 1, 0.12) << e;
  // Too few dimensions for a discrete walk: refused.
  const qmc::Sequence short_seq = sv::walk_sequence("sobol", sv::walk_dimensions(m), 1, 16);
  EXPECT_THROW(pass.trace(short_seq, {m, sv::Termination::Discrete}, 0, 16, 1, t), std::invalid_argument);
  EXPECT_THROW(pass.trace(seq, {m, sv::Termination::Hybrid, 0.0}, 0, 16, 1, t), std::invalid_argument);
}

TEST(Particle, PlainSobolsFirstPointsDoNotOutliveTheirWalks) {
  // Plain Sobol's point 0 is all zeros: u < q in every roulette, so with every dimension
  // native its path walks to the cap, along the normal. walk_sequence's native limit
  // (the 10^-3 walk's 20 dimensions here) gives it padding past them.
  sc::Scene cube = data_scene("cube");
  sc::make_analytic(cube, {0.5, 0.5, 0.5}, {0.5, 0.5, 0.5});
  const sc::RayCaster caster(cube);
  const sv::ParticlePass pass(cube, caster);
  const std::uint32_t m = sv::default_walk_bounces(0.5, sv::Termination::Roulette);
  ASSERT_EQ(m, 52u);                                                         // 2^-54 < 2^-53
  EXPECT_EQ(sv::default_walk_bounces(0.5, sv::Termination::Truncated), 8u);  // 2^-10 < 10^-3
  EXPECT_EQ(sv::default_walk_bounces(0.5, sv::Termination::Roulette, 1e-3), 8u);
  const std::uint32_t native = sv::walk_native_dimensions(0.5, sv::Termination::Roulette);
  ASSERT_EQ(native, 20u);
  EXPECT_EQ(sv::walk_native_dimensions(0.5, sv::Termination::Discrete), 36u);
  EXPECT_EQ(sv::walk_native_dimensions(0.5, sv::Termination::Truncated), 0u);
  const sv::WalkOptions walk{m, sv::Termination::Roulette};
  auto rays_of_point_0 = [&](std::uint32_t limit) {
    sv::Tallies t;
    pass.trace(sv::walk_sequence("sobol", sv::walk_dimensions(m), 0, 1, limit), walk, 0, 1, 1, t);
    return t.rays;
  };
  EXPECT_EQ(rays_of_point_0(0), m + 1);  // every dimension native: to the cap
  // With the limit it survives the 8 roulettes of the native dimensions, then the padding's.
  const std::uint64_t limited = rays_of_point_0(native);
  EXPECT_GE(limited, 9u);
  EXPECT_LT(limited, 30u);  // 9 + the padding's: 22 more survivals in a row would be 2^-22
  // The first 2^12 points: about 2 rays a path (1/(1 - rho)), none past the cap's tail.
  sv::Tallies t;
  pass.trace(sv::walk_sequence("sobol", sv::walk_dimensions(m), 0, 4096, native), walk, 0, 4096, 2, t);
  EXPECT_NEAR(static_cast<double>(t.rays) / 4096.0, 2.0, 0.01);  // Sobol's survivals are exact to 1/4096 per bounce
  EXPECT_EQ(t.truncated, (std::array<sv::Tally, 3>{}));
}

TEST(Particle, RouletteIsUnbiasedAndMirrorsKeepTheFurnace) {
  sc::Scene cube = data_scene("cube");
  sc::make_analytic(cube, {0.5, 0.5, 0.5}, {0.5, 0.5, 0.5});
  const auto sol = solve(cube, qmc::SequenceKind::SobolOwen, 100000, 60, 2, sv::Termination::Roulette, 1);
  // Roulette's estimate of the mean is not exact per run: 100000 paths of about 2 deposits,
  // relative spread ~3e-3; 1e-2 is over three standard deviations.
  EXPECT_NEAR(mean_radiance(cube, sol).r, 1.0, 1e-2);
  // A perfect mirror wall: the diffuse walls still see L = 1 everywhere.
  const sc::Scene plain = data_scene("cube");
  sc::SceneDescription mirrored_d = plain.description();
  for (std::size_t t = 0; t < plain.triangle_count(); ++t)
    if (plain.normal()[t].x > 0.5) {  // the x = 0 wall
      mirrored_d.materials.push_back({"mirror", sc::MaterialKind::Mirror, {1, 1, 1}, {}});
      mirrored_d.triangle_material[t] = static_cast<std::uint32_t>(mirrored_d.materials.size() - 1);
    }
  sc::Scene mirrored(std::move(mirrored_d));
  sc::make_analytic(mirrored, {0.5, 0.5, 0.5}, {0.5, 0.5, 0.5});
  const auto m = solve(mirrored, qmc::SequenceKind::Sobol, 100000, 40);
  EXPECT_NEAR(mean_radiance(mirrored, m).r, 1.0, 1e-3);  // the truncation bias is 0.5^40; 1e-3 allows the noise of mirror paths
  for (std::size_t t = 0; t < mirrored.triangle_count(); ++t) {
    if (mirrored.material_of(t).is_mirror()) {
      EXPECT_EQ(m.reflected[t].r, 0.0);
      continue;
    }
    EXPECT_NEAR(m.emitted[t].r + m.reflected[t].r, 1.0, 0.03) << t;  // per triangle: QMC noise at 10^5
  }
}

TEST(Particle, EnergyIsConservedExactly) {
  for (const char* name : {"cube", "cornell-box", "living-room"}) {
    const sc::Scene s = data_scene(name);
    const auto sol = solve(s, qmc::SequenceKind::Sobol, 5000, 6);
    const sv::Tallies& t = sol.tallies;
    for (std::size_t c = 0; c < 3; ++c)
      EXPECT_TRUE(t.emitted[c] == t.absorbed[c] + t.escaped[c] + t.truncated[c]) << name << " channel " << c;
    if (std::string(name) == "cornell-box") {
      EXPECT_GT(t.escaped[0], 0u);  // open at the front
    } else {
      EXPECT_EQ(t.escaped[0], 0u) << name;
    }
  }
}

TEST(Particle, ParallelSquaresGiveTheFormFactor) {
  // An emitting unit square (L0 = 1, rho = 0) facing a receiving one (rho = 0.5) at
  // distance 1: the receiver's reflected radiance is rho L0 F with F the form factor of
  // directly opposed squares (X = Y = 1, Howell C-11): open scene, one bounce.
  sc::SceneDescription s_d;
  s_d.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  s_d.triangles = {{0, 1, 2}, {0, 2, 3}, {4, 6, 5}, {4, 7, 6}};
  s_d.materials = {{"lamp", sc::MaterialKind::Diffuse, {0, 0, 0}, {1, 1, 1}},
                   {"wall", sc::MaterialKind::Diffuse, {0.5, 0.5, 0.5}, {}}};
  s_d.triangle_material = {0, 0, 1, 1};
  sc::Scene s(std::move(s_d));
  const double x = 1, y = 1;
  const double f = 2 / (M_PI * x * y) *
                   (std::log(std::sqrt((1 + x * x) * (1 + y * y) / (1 + x * x + y * y))) +
                    x * std::sqrt(1 + y * y) * std::atan(x / std::sqrt(1 + y * y)) +
                    y * std::sqrt(1 + x * x) * std::atan(y / std::sqrt(1 + x * x)) - x * std::atan(x) - y * std::atan(y));
  EXPECT_NEAR(f, 0.19982, 1e-5);
  const auto sol = solve(s, qmc::SequenceKind::Sobol, 1u << 20, 1);
  // 2^20 Sobol paths: the hit indicator's integration error is about 1e-4 here; each
  // receiving triangle gets the same F by symmetry. 2e-3 absolute on 0.1.
  for (std::size_t t : {2u, 3u}) EXPECT_NEAR(sol.reflected[t].r, 0.5 * f, 2e-3) << t;
  EXPECT_EQ(sol.reflected[0].r, 0.0);  // the lamp reflects nothing
}

TEST(Particle, BitwiseIdenticalForAnyThreadCountAndResume) {
  const sc::Scene s = data_scene("cornell-box-mirror");
  const auto one = solve(s, qmc::SequenceKind::HaltonOwen, 3000, 6, 1);
  const auto two = solve(s, qmc::SequenceKind::HaltonOwen, 3000, 6, 2);
  const auto four = solve(s, qmc::SequenceKind::HaltonOwen, 3000, 6, 4);
  EXPECT_TRUE(one.tallies == two.tallies);
  EXPECT_TRUE(one.tallies == four.tallies);
  // Resume: 1000 paths, then 2000 more, equals 3000 at once.
  sv::Tallies t = qmcrad::test::solve_range(s, qmc::SequenceKind::HaltonOwen, 0, 1000, 6, 3).tallies;
  t += qmcrad::test::solve_range(s, qmc::SequenceKind::HaltonOwen, 1000, 2000, 6, 1).tallies;
  EXPECT_TRUE(t == one.tallies);
}

TEST(Particle, LargeScenesBufferDepositsWithTheSameResult) {
  // Past 43690 surfaces a thread buffers its deposits instead of holding its own tallies
  // (particle.hpp): the cube with every face a 70 x 70 grid (58800 triangles). The result is
  // the same integers for 1 and 3 threads and split runs, and the furnace stays exact on
  // average (every path deposits sum rho^j wherever it goes).
  sc::SceneDescription s_d = data_scene("cube").description();
  const sc::Scene coarse(s_d);
  s_d.vertices.clear();
  s_d.triangles.clear();
  s_d.triangle_material.clear();
  s_d.two_sided.clear();
  constexpr std::uint32_t g = 70;
  for (std::size_t t = 0; t < coarse.triangle_count(); t += 2) {  // the cube's faces are triangle pairs
    // The face's quad: the first triangle's corners a, b, c and the fourth corner.
    const sc::Vec3 a = coarse.vertex(t, 0), b = coarse.vertex(t, 1), c = coarse.vertex(t, 2);
    sc::Vec3 d{};
    for (int k = 0; k < 3; ++k) {
      const sc::Vec3 v = coarse.vertex(t + 1, k);
      if (sc::length(v - a) > 1e-9 && sc::length(v - b) > 1e-9 && sc::length(v - c) > 1e-9) d = v;
    }
    // a-b-c-d is not necessarily a cycle; order the quad around its centre, keeping the
    // face's winding (its normal).
    const sc::Vec3 n = coarse.normal()[t];
    std::array<sc::Vec3, 4> q{a, b, c, d};
    const sc::Vec3 centre = 0.25 * (a + b + c + d);
    const sc::Vec3 e0 = q[0] - centre, e1 = sc::cross(n, e0);
    std::sort(q.begin(), q.end(), [&](const sc::Vec3& x, const sc::Vec3& y) {
      return std::atan2(sc::dot(x - centre, e1), sc::dot(x - centre, e0)) <
             std::atan2(sc::dot(y - centre, e1), sc::dot(y - centre, e0));
    });
    const auto base = static_cast<std::uint32_t>(s_d.vertices.size());
    for (std::uint32_t i = 0; i <= g; ++i)
      for (std::uint32_t j = 0; j <= g; ++j) {
        const double x = double(i) / g, y = double(j) / g;
        s_d.vertices.push_back((1 - x) * (1 - y) * q[0] + x * (1 - y) * q[1] + x * y * q[2] + (1 - x) * y * q[3]);
      }
    for (std::uint32_t i = 0; i < g; ++i)
      for (std::uint32_t j = 0; j < g; ++j) {
        const std::uint32_t v00 = base + i * (g + 1) + j, v10 = v00 + g + 1, v11 = v10 + 1, v01 = v00 + 1;
        s_d.triangles.push_back({v00, v10, v11});
        s_d.triangles.push_back({v00, v11, v01});
        for (int k = 0; k < 2; ++k) {
          s_d.triangle_material.push_back(coarse.triangle_material()[t]);
          s_d.two_sided.push_back(0);
        }
      }
  }
  sc::make_analytic(s_d, {0.5, 0.5, 0.5}, {0.5, 0.5, 0.5});
  sc::Scene s(std::move(s_d));
  ASSERT_EQ(s.triangle_count(), 6u * 2 * g * g);
  for (std::size_t t = 0; t < s.triangle_count(); ++t)
    ASSERT_NEAR(sc::dot(s.normal()[t], coarse.normal()[2 * (t / (2 * g * g))]), 1, 1e-9);
  const auto one = solve(s, qmc::SequenceKind::Sobol, 20000, 6, 1);
  const auto three = solve(s, qmc::SequenceKind::Sobol, 20000, 6, 3);
  EXPECT_TRUE(one.tallies == three.tallies);
  EXPECT_EQ(one.tallies.back_face_hits, 0u);
  EXPECT_NEAR(mean_radiance(s, one).r, truncated_series(0.5, 0.5, 6), kQuantisation);
  sv::Tallies t = qmcrad::test::solve_range(s, qmc::SequenceKind::Sobol, 0, 7000, 6).tallies;
  t += qmcrad::test::solve_range(s, qmc::SequenceKind::Sobol, 7000, 13000, 6).tallies;
  EXPECT_TRUE(t == one.tallies);
}

// The pass's contract with its callers: tallies of another scene throw (they used to be
// zeroed silently), terminations and replicate seeds have one parser and one rule.
TEST(ParticlePass, ContractWithItsCallers) {
  const sc::Scene s = data_scene("cube");
  const sc::RayCaster caster(s);
  const sv::ParticlePass pass(s, caster);
  const qmc::Sequence seq = sv::walk_sequence("sobol", sv::walk_dimensions(3), 0, 100);
  sv::Tallies other;
  other.resize(pass.surface_map().size() + 1);
  EXPECT_THROW(pass.trace(seq, {3}, 0, 10, 1, other), std::invalid_argument);
  sv::Tallies fresh;  // empty tallies are sized
  pass.trace(seq, {3}, 0, 10, 1, fresh);
  EXPECT_EQ(fresh.incoming.size(), pass.surface_map().size());
  EXPECT_EQ(fresh.paths, 10u);
  EXPECT_EQ(pass.new_tallies().incoming.size(), pass.surface_map().size());

  EXPECT_EQ(sv::parse_termination("roulette"), sv::Termination::Roulette);
  for (const char* name : {"truncated", "roulette", "hybrid", "discrete"})
    EXPECT_EQ(sv::termination_name(sv::parse_termination(name)), name);
  EXPECT_EQ(sv::termination_name(sv::parse_termination("truncated")), "truncated");
  EXPECT_THROW(sv::parse_termination("russian"), std::invalid_argument);

  // Past Sobol's 3667 dimensions the walk's sequence is padded.
  const qmc::Sequence padded = sv::walk_sequence("sobol", 4000, 0, 1);
  EXPECT_EQ(padded.native_dims(), 3667u);
  EXPECT_EQ(padded.dims(), 4000u);

  EXPECT_EQ(sv::replicate_seed("sobol-owen", 7, 2, 3, 100, 8), 9u);
  EXPECT_EQ(sv::replicate_seed("lcg", 7, 2, 3, 100, 8), 7u + 2 * 800);  // disjoint stretches of the stream
  EXPECT_EQ(sv::replicate_seed("sobol", 7, 0, 1, 100, 8), 7u);          // a fixed kind's one run
  EXPECT_THROW(sv::replicate_seed("sobol", 7, 1, 2, 100, 8), qmc::QmcError);
  EXPECT_THROW(sv::replicate_seed("icg", 0, 1, 1000, 1000000, 100), qmc::QmcError);  // would wrap the period
}

// The particle pass on an element mesh: each hit lands in the element that holds it, so a
// triangle's elements share out exactly its tally (integers, bitwise), the result does not
// depend on the thread count, and the furnace is exact on every element.
TEST(ElementPass, ElementsShareOutTheirTriangleExactly) {
  sc::Scene s = data_scene("cube");
  sc::make_analytic(s, {0.5, 0.5, 0.5}, {0.5, 0.5, 0.5});
  const sc::RayCaster caster(s);
  const sv::ElementMesh mesh = sv::ElementMesh::uniform(s.triangle_count(), 2);
  const sv::ParticlePass plain(s, caster), fine(s, caster, &mesh);
  ASSERT_EQ(fine.surfaces(), mesh.size());
  const std::uint32_t bounces = 12;
  const std::uint64_t paths = 400000;
  const qmc::Sequence seq = sv::walk_sequence("sobol", sv::walk_dimensions(bounces), 0, paths);
  sv::Tallies whole, one, two;
  plain.trace(seq, {bounces}, 0, paths, 2, whole);
  fine.trace(seq, {bounces}, 0, paths, 1, one);
  fine.trace(seq, {bounces}, 0, paths, 2, two);
  EXPECT_EQ(one, two);
  for (std::uint32_t t = 0; t < s.triangle_count(); ++t) {
    std::array<sv::Tally, 3> sum{};
    for (std::uint32_t i = mesh.first(t); i < mesh.first(t + 1); ++i)
      for (std::size_t c = 0; c < 3; ++c) sum[c] += one.incoming[i][c];
    EXPECT_TRUE(sum == whole.incoming[t]) << "triangle " << t;
  }
  EXPECT_EQ(one.rays, whole.rays);

  // The furnace: L = 1 on every element, up to the truncation (0.5^14) and the noise.
  sv::Solution sol;
  sol.total_power = fine.total_power();
  sol.tallies = one;
  sol.compute_radiance(s, mesh);
  ASSERT_EQ(sol.elements->size(), mesh.size());
  double worst = 0, area = 0;
  for (std::size_t i = 0; i < mesh.size(); ++i) {
    worst = std::max(worst, std::abs((sol.emitted[i] + sol.reflected[i]).max() - 1));
    area += sol.area[i];
  }
  EXPECT_NEAR(area, s.total_area(), 1e-12 * s.total_area());
  // The worst of the 192 elements was 2.9% off at 10^5 paths and 1.5% at 4 x 10^5 (it
  // halves as N quadruples, as noise does): 3% is twice what noise gives here, while a
  // deposit in the wrong element (an element of the neighbouring quarter, a quarter of
  // the area) would put it 100% off.
  EXPECT_LT(worst, 0.03);
}

// Two-sided triangles: each element has a back surface of its own, and the backs share out
// the triangle's back tally exactly.
TEST(ElementPass, TwoSidedElementsHaveBacksOfTheirOwn) {
  sc::Scene s = data_scene("teapot-box");
  sc::make_analytic(s, {0.5, 0.5, 0.5}, {0.5, 0.5, 0.5});
  const sc::RayCaster caster(s);
  const sv::ElementMesh mesh = sv::ElementMesh::uniform(s.triangle_count(), 1);
  const sv::ParticlePass plain(s, caster), fine(s, caster, &mesh);
  const sv::SurfaceMap back(s, mesh);
  std::size_t two_sided = 0;
  for (std::uint32_t t = 0; t < s.triangle_count(); ++t) two_sided += s.two_sided()[t] ? 1u : 0u;
  ASSERT_GT(two_sided, 0u);
  EXPECT_EQ(fine.surfaces(), mesh.size() + 4 * two_sided);
  const qmc::Sequence seq = sv::walk_sequence("sobol", sv::walk_dimensions(6), 0, 20000);
  sv::Tallies whole, parts;
  plain.trace(seq, {6}, 0, 20000, 2, whole);
  fine.trace(seq, {6}, 0, 20000, 2, parts);
  std::size_t checked = 0;
  for (std::uint32_t t = 0; t < s.triangle_count(); ++t) {
    if (!s.two_sided()[t]) continue;
    std::array<sv::Tally, 3> sum{};
    for (std::uint32_t i = mesh.first(t); i < mesh.first(t + 1); ++i)
      for (std::size_t c = 0; c < 3; ++c) sum[c] += parts.incoming[back.back(i)][c];
    EXPECT_TRUE(sum == whole.incoming[plain.surface_map().back(t)]) << "triangle " << t;
    ++checked;
  }
  EXPECT_EQ(checked, two_sided);
}
