// The solver where scenes are unkind (docs/NUMERICS.md): reflectance near 1 and 0, scale
// and position, tiny and sliver triangles, emission from 1e-20 to 1e20, path indices past
// 2^32, tallies of 10^9 deposits, degenerate cameras and image sizes.

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "qmcrad/qmc/error.hpp"
#include "qmcrad/scene/import.hpp"
#include "qmcrad/solver/metrics.hpp"
#include "qmcrad/solver/particle.hpp"
#include "qmcrad/solver/render.hpp"
#include "qmcrad/solver/solution.hpp"
#include "qmcrad/solver/walk.hpp"

#include "helpers.hpp"

namespace sc = qmcrad::scene;
namespace sv = qmcrad::solver;
namespace qmc = qmcrad::qmc;
using qmcrad::test::data_scene;
using qmcrad::test::mean_radiance;
using qmcrad::test::solve;
using qmcrad::test::solve_range;
using qmcrad::test::truncated_series;

namespace {

double radiance(const sv::Solution& sol, std::size_t t) { return sol.emitted[t].r + sol.reflected[t].r; }

bool all_finite(const sv::Solution& sol) {
  for (std::size_t t = 0; t < sol.reflected.size(); ++t)
    for (const sc::Color* c : {&sol.emitted[t], &sol.reflected[t], &sol.reflected_back[t]})
      if (!std::isfinite(c->r) || !std::isfinite(c->g) || !std::isfinite(c->b)) return false;
  return true;
}

}  // namespace

TEST(Numerics, ReflectanceNearOneGrowsMAndStaysExactOnAverage) {
  // rho = 0.9, 0.99, 0.999 in the furnace cube: exact L = L0 / (1 - rho) = 5, 50, 500. The
  // automatic M (rho^(M+2) < 1e-3) is 64, 686 and 6903 bounces, 132 to 13810 dimensions:
  // past Sobol's 3667 the walk runs on the documented padding. In a closed furnace every
  // path deposits sum_j rho^j wherever it goes, so the area-weighted mean is the truncated
  // series exactly (up to the 2^-60 quantisation: below 1e-12 relative here), and the
  // truncation leaves it rho^(M+2) < 1e-3 below L0 / (1 - rho). Per triangle: the largest
  // relative error at N = 2048 is 3.7e-2 (rho = 0.9), 8.7e-3 (0.99) and 3.8e-3 (0.999)
  // measured (the long walks visit every wall hundreds of times, so it falls as rho
  // grows); the bounds allow a factor 3.
  const struct {
    double rho;
    std::uint32_t m;
    double per_triangle;
  } cases[] = {{0.9, 64, 0.11}, {0.99, 686, 0.026}, {0.999, 6903, 0.012}};
  for (const auto& c : cases) {
    sc::Scene cube = data_scene("cube");
    sc::make_analytic(cube, {c.rho, c.rho, c.rho}, {0.5, 0.5, 0.5});
    const std::uint32_t m = sv::default_bounces(c.rho);
    EXPECT_EQ(m, c.m) << c.rho;
    const auto sol = solve(cube, qmc::SequenceKind::Sobol, 2048, m);
    ASSERT_TRUE(all_finite(sol));
    const double series = truncated_series(c.rho, 0.5, m), exact = 0.5 / (1 - c.rho);
    EXPECT_NEAR(mean_radiance(cube, sol).r / series, 1, 1e-12) << c.rho;
    EXPECT_GT(series / exact, 1 - 1e-3) << c.rho;
    double worst = 0;
    for (std::size_t t = 0; t < cube.triangle_count(); ++t) worst = std::max(worst, std::abs(radiance(sol, t) / series - 1));
    EXPECT_LT(worst, c.per_triangle) << c.rho;
    EXPECT_EQ(sol.tallies.rays, 2048u * (m + 1));
    EXPECT_EQ(sol.tallies.back_face_hits, 0u);
  }
}

TEST(Numerics, RouletteNearOneIsUnbiasedWithinItsSpread) {
  // Roulette on rho = 0.99 and 0.999: a walk survives each bounce with probability rho,
  // so its length is geometric (mean 1/(1 - rho)) and its deposit relative spread about 1
  // per path; with Owen-scrambled Sobol and N = 2^13 the area mean is off by 0.4% and
  // 1.2% measured. The bound 3% is about 3 sigma of plain Monte Carlo (1/sqrt(N) = 1.1%).
  // Walks are capped at the default M of roulette (3654 and 36717), which removes less
  // than 2^-53 of the power.
  for (const double rho : {0.99, 0.999}) {
    sc::Scene cube = data_scene("cube");
    sc::make_analytic(cube, {rho, rho, rho}, {0.5, 0.5, 0.5});
    const std::uint32_t m = sv::default_walk_bounces(rho, sv::Termination::Roulette);
    EXPECT_LT(std::pow(rho, m + 2), 0x1p-53);
    const auto sol = solve(cube, qmc::SequenceKind::SobolOwen, 8192, m, 2, sv::Termination::Roulette, 5);
    ASSERT_TRUE(all_finite(sol));
    EXPECT_NEAR(mean_radiance(cube, sol).r / (0.5 / (1 - rho)), 1, 0.03) << rho;
    // The mean walk is about 1/(1 - rho) segments long, not M + 1 (0.4% and 1.2% off
    // measured, the same spread as the mean).
    const double segments = static_cast<double>(sol.tallies.rays) / 8192;
    EXPECT_NEAR(segments * (1 - rho), 1, 0.1) << rho;
  }
}

TEST(Numerics, ReflectanceOneIsRefused) {
  // The series does not converge in a closed scene at rho = 1: default_bounces refuses it
  // (and the MTL reader clamps Kd >= 1 to 0.999 with a warning, tests/scene).
  EXPECT_THROW(sv::default_bounces(1.0), std::invalid_argument);
  sc::SceneDescription cube = data_scene("cube").description();
  cube.materials[0].reflectance = {1, 1, 1};
  EXPECT_THROW((void)sc::Scene(cube), sc::SceneError);
}

TEST(Numerics, ReflectanceZeroIsEmissionOnly) {
  // rho = 0: M = 0, one segment per path; every particle is absorbed where it lands, so
  // L_A = 0 exactly (no 0/0) and L = L0 everywhere, which is the exact L0 / (1 - 0).
  sc::Scene cube = data_scene("cube");
  sc::make_analytic(cube, {0, 0, 0}, {0.5, 0.5, 0.5});
  const std::uint32_t m = sv::default_bounces(0);
  EXPECT_EQ(m, 0u);
  auto sol = solve(cube, qmc::SequenceKind::Sobol, 4096, m);
  ASSERT_TRUE(all_finite(sol));
  for (std::size_t t = 0; t < cube.triangle_count(); ++t) {
    EXPECT_EQ(sol.reflected[t], (sc::Color{0, 0, 0}));
    EXPECT_EQ(sol.emitted[t], (sc::Color{0.5, 0.5, 0.5}));
  }
  sol.settings.analytic = true;
  sol.settings.analytic_reflectance = {0, 0, 0};
  const sv::SolutionErrors e = sv::solution_errors(sol, nullptr);
  EXPECT_EQ(e.delta_sigma, 0);
  EXPECT_EQ(e.max_error, 0);
  EXPECT_EQ(sol.tallies.rays, 4096u);
}

TEST(Numerics, SameSolutionAtAnyScaleAndPlace) {
  // The furnace cube at 1 mm, 1 m and 10 km, and at 1 m translated 10^5 m: the walks see
  // the same geometry up to rounding (the BVH is centred, the ray offset is 1e-6 of the
  // diagonal), so the per-triangle radiance agrees with the 1 m solution to 1e-9 relative
  // where a path's hit does not change triangle; a path whose hit lands within rounding of
  // an edge may change triangle, a change of 1/N of a triangle's tally. Measured: at most
  // 1.1e-16 (no path changes triangle); the bound 1e-3 allows a few such paths of 2^15.
  const auto reference = [] {
    sc::Scene cube = data_scene("cube");
    sc::make_analytic(cube, {0.5, 0.5, 0.5}, {0.5, 0.5, 0.5});
    return solve(cube, qmc::SequenceKind::Sobol, 32768, 9);
  }();
  const struct {
    double scale;
    double shift;
  } cases[] = {{1e-3, 0}, {1e4, 0}, {1, 1e5}, {1e-3, 1e5}};
  for (const auto& c : cases) {
    sc::SceneDescription cube_d = data_scene("cube").description();
    for (auto& v : cube_d.vertices) v = c.scale * v + sc::Vec3{c.shift, -c.shift, c.shift};
    sc::make_analytic(cube_d, {0.5, 0.5, 0.5}, {0.5, 0.5, 0.5});
    sc::Scene cube(std::move(cube_d));
    const auto sol = solve(cube, qmc::SequenceKind::Sobol, 32768, 9);
    ASSERT_TRUE(all_finite(sol));
    double worst = 0;
    for (std::size_t t = 0; t < cube.triangle_count(); ++t)
      worst = std::max(worst, std::abs(radiance(sol, t) / radiance(reference, t) - 1));
    EXPECT_LT(worst, 1e-3) << "scale " << c.scale << " shift " << c.shift;
    EXPECT_EQ(sol.tallies.back_face_hits, 0u) << "scale " << c.scale << " shift " << c.shift;
    EXPECT_EQ(sol.tallies.escaped, reference.tallies.escaped);
  }
}

TEST(Numerics, TinyAndSliverTrianglesGiveFiniteRadianceAndUnhitOnesAreCounted) {
  // The furnace cube with two extra triangles 1e-4 above the floor, facing up, next to a
  // wall: one of 1e-9 of the largest triangle's area and a sliver 1 m long and 1e-7 m
  // wide. Their estimate is finite for any N; a triangle no particle reached has L_A = 0
  // (L = L0) and is counted. A triangle of area fraction a, hit about a / (1 - rho) times
  // per path, needs N >> (1 - rho) / a paths before its estimate means anything: 10^9
  // here for the tiny one.
  sc::SceneDescription cube_d = data_scene("cube").description();
  const auto base = static_cast<std::uint32_t>(cube_d.vertices.size());
  const double h = 1e-4, w = std::sqrt(2 * 0.5 * 1e-9);  // legs w: area 1e-9 of a 0.5 m^2 triangle
  cube_d.vertices.push_back({0.01, h, 0.01});
  cube_d.vertices.push_back({0.01, h, 0.01 + w});
  cube_d.vertices.push_back({0.01 + w, h, 0.01});
  cube_d.vertices.push_back({0.0001, h, 0.1});
  cube_d.vertices.push_back({0.0001, h, 0.9});
  cube_d.vertices.push_back({0.0001 + 1e-7, h, 0.5});
  // Counter-clockwise seen from above (+y): the normal points up.
  cube_d.triangles.push_back({base, base + 1, base + 2});
  cube_d.triangles.push_back({base + 3, base + 4, base + 5});
  cube_d.triangle_material.push_back(cube_d.triangle_material[0]);
  cube_d.triangle_material.push_back(cube_d.triangle_material[0]);
  cube_d.two_sided.push_back(0);
  cube_d.two_sided.push_back(0);
  sc::make_analytic(cube_d, {0.5, 0.5, 0.5}, {0.5, 0.5, 0.5});
  sc::Scene cube(std::move(cube_d));
  const std::size_t tiny = cube.triangle_count() - 2, sliver = cube.triangle_count() - 1;
  ASSERT_GT(cube.normal()[tiny].y, 0.99);
  ASSERT_GT(cube.normal()[sliver].y, 0.99);
  EXPECT_NEAR(cube.area()[tiny] / 0.5, 1e-9, 1e-12);
  for (const std::uint64_t n : {16u, 4096u, 65536u}) {
    const auto sol = solve(cube, qmc::SequenceKind::Sobol, n, 9);
    ASSERT_TRUE(all_finite(sol)) << n;
    const std::size_t unhit = sol.unhit_triangles(cube);
    EXPECT_GE(unhit, 1u) << n;  // the tiny one, at these N
    EXPECT_EQ(sol.reflected[tiny], (sc::Color{0, 0, 0})) << n;
    std::size_t zero = 0;
    for (std::size_t t = 0; t < cube.triangle_count(); ++t)
      if (sol.reflected[t] == sc::Color{0, 0, 0}) ++zero;
    EXPECT_EQ(unhit, zero) << n;
  }
}

TEST(Numerics, EmissionFrom1e20To1e20ScalesLinearly) {
  // The tallies count power in 2^-60 units of each channel's total S_c / N, and the
  // radiance is that times S_c: solutions of L0 = 1e-20, 1 and 1e20 agree after dividing
  // by L0 to double rounding. (The integer tallies themselves differ in their last ~17
  // bits of ~71: a light's share P_k / S_c is a double whose rounding depends on the
  // scale; 1e-16 relative measured.) In one scene, channels of 1e-20, 1 and 1e20 each keep
  // their precision: the lights are chosen by per-channel power.
  const auto solve_emission = [](const sc::Color& e) {
    sc::Scene cube = data_scene("cube");
    sc::make_analytic(cube, {0.5, 0.5, 0.5}, e);
    return solve(cube, qmc::SequenceKind::Halton, 8192, 9);
  };
  const auto one = solve_emission({1, 1, 1});
  for (const double scale : {1e-20, 1e20}) {
    const auto s = solve_emission({scale, scale, scale});
    ASSERT_TRUE(all_finite(s));
    for (std::size_t k = 0; k < one.tallies.incoming.size(); ++k)
      EXPECT_NEAR(static_cast<double>(s.tallies.incoming[k][0]) / static_cast<double>(one.tallies.incoming[k][0]), 1, 1e-15);
    for (std::size_t t = 0; t < one.reflected.size(); ++t) EXPECT_NEAR(s.reflected[t].r / scale / one.reflected[t].r, 1, 1e-15);
  }
  const auto mixed = solve_emission({1e-20, 1, 1e20});
  ASSERT_TRUE(all_finite(mixed));
  for (std::size_t t = 0; t < one.reflected.size(); ++t) {
    EXPECT_NEAR(mixed.reflected[t].r / 1e-20 / one.reflected[t].r, 1, 1e-15);
    EXPECT_NEAR(mixed.reflected[t].g / one.reflected[t].g, 1, 1e-15);
    EXPECT_NEAR(mixed.reflected[t].b / 1e20 / one.reflected[t].b, 1, 1e-15);
  }
}

TEST(Numerics, PathIndicesCross2To32WithoutWrapping) {
  // A run from i = 2^32 - 10 across 2^32: the same tallies in one piece or split at 2^32,
  // and not those of i = 0..19 (a 32-bit index would wrap to them). Every coordinate of
  // those points is below 1.
  sc::Scene cube = data_scene("cube");
  sc::make_analytic(cube, {0.5, 0.5, 0.5}, {0.5, 0.5, 0.5});
  const std::uint64_t start = (std::uint64_t{1} << 32) - 10;
  for (const auto kind :
       {qmc::SequenceKind::Sobol, qmc::SequenceKind::Halton, qmc::SequenceKind::SobolOwen, qmc::SequenceKind::Random}) {
    const std::string name(qmc::sequence_info(kind).name);
    const auto whole = solve_range(cube, kind, start, 20, 5);
    auto low = solve_range(cube, kind, start, 10, 5);
    const auto high = solve_range(cube, kind, start + 10, 10, 5);
    low.tallies += high.tallies;
    EXPECT_EQ(whole.tallies, low.tallies) << name;
    EXPECT_NE(whole.tallies.incoming, solve(cube, kind, 20, 5).tallies.incoming) << name;
    const qmc::Sequence seq({.kind = kind, .dims = sv::walk_dimensions(5)});
    for (std::uint64_t i = start; i < start + 20; ++i)
      for (std::uint32_t j = 0; j < seq.dims(); ++j) {
        const double u = seq.sample(i, j);
        ASSERT_TRUE(u >= 0 && u < 1) << name << " i=" << i << " j=" << j;
      }
  }
  // The LCG's stream has period 2^31 - 2: a point past it is refused, not wrapped.
  const qmc::Sequence lcg({.kind = qmc::SequenceKind::Lcg, .dims = 14});
  EXPECT_THROW((void)lcg.sample(start, 0), qmc::QmcError);
}

TEST(Numerics, TalliesOfABillionDepositsStayExact) {
  // The accumulator is a 128-bit integer of 2^-60 units; a deposit is below 3 x 2^60 (a
  // path's whole power), so 10^9 of them stay below 3.5e27, far under 2^128 = 3.4e38.
  // Sum 10^9 varied deposits into a tally and check the sum against the same sum kept in
  // two 64-bit halves with explicit carries.
  sv::Tallies t;
  t.resize(1);
  std::uint64_t lo = 0, hi = 0, x = 0x9E3779B97F4A7C15ull;
  constexpr std::uint64_t kMax = 3 * (std::uint64_t{1} << 60) - 1;
  for (std::uint32_t k = 0; k < 1000000000u; ++k) {
    x = x * 6364136223846793005ull + 1442695040888963407ull;  // Knuth's MMIX LCG
    const std::uint64_t d = k % 4 == 0 ? kMax : (x >> 2) % kMax;
    t.incoming[0][0] += d;
    const std::uint64_t before = lo;
    lo += d;
    hi += lo < before ? 1 : 0;
  }
  const sv::Tally expected = sv::Tally::from_words(lo, hi);
  EXPECT_EQ(t.incoming[0][0], expected);
  EXPECT_GT(hi, 0u);  // the sum did pass 2^64
  sv::Tallies twice = t;
  twice += t;
  EXPECT_EQ(twice.incoming[0][0], expected + expected);
}

TEST(Numerics, DegenerateCamerasAreRefusedAndExtremeImageSizesRender) {
  sc::SceneDescription cube_d = data_scene("cube").description();
  sc::make_analytic(cube_d, {0.5, 0.5, 0.5}, {0.5, 0.5, 0.5});
  sc::Scene cube(std::move(cube_d));
  const sc::RayCaster caster(cube);
  const auto sol = solve(cube, qmc::SequenceKind::Sobol, 4096, 9);
  sv::RenderOptions o;
  o.spp = 1;
  o.gather = 1;
  o.threads = 2;
  sc::Camera cam = cube.cameras().front();
  sc::Camera zero_fov = cam;
  zero_fov.fov_y = 0;
  EXPECT_THROW(sv::render(cube, caster, sol, zero_fov, o), sc::SceneError);
  sc::Camera full_fov = cam;
  full_fov.fov_y = 180;
  EXPECT_THROW(sv::render(cube, caster, sol, full_fov, o), sc::SceneError);
  sc::Camera parallel = cam;
  parallel.up = parallel.look_at - parallel.eye;
  EXPECT_THROW(sv::render(cube, caster, sol, parallel, o), sc::SceneError);
  sc::Camera nan_eye = cam;
  nan_eye.eye.x = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(sv::render(cube, caster, sol, nan_eye, o), sc::SceneError);
  // 1 x 1 and 16384 x 16 (a horizontal field of view of 179.9 degrees at fov_y 75): every
  // pixel finite and non-negative; in the furnace (L = 1 everywhere up to the solution's
  // error) the image mean is near 1.
  for (const auto& [w, h] : {std::pair{1u, 1u}, std::pair{16384u, 16u}}) {
    o.width = w;
    o.height = h;
    o.spp = w == 1 ? 64 : 1;
    o.gather = w == 1 ? 16 : 1;
    const auto img = sv::render(cube, caster, sol, cam, o);
    ASSERT_EQ(img.rgb.size(), std::size_t{w} * h * 3);
    double mean = 0, lo = 1e300, hi = 0;
    for (const float v : img.rgb) {
      ASSERT_TRUE(std::isfinite(v) && v >= 0) << w << "x" << h;
      mean += static_cast<double>(v);
      lo = std::min(lo, double{v});
      hi = std::max(hi, double{v});
    }
    mean /= static_cast<double>(img.rgb.size());
    // 1 x 1, 64 eye samples: the solution's per-triangle error at 4096 paths (RMS 0.012,
    // up to 3x that on one triangle) and the direct light's noise; measured 0.978.
    // 16384 x 16, one sample each: single pixels scatter (0.74 to 3.6 measured, the
    // one-sample light choice), their mean over 262144 pixels does not (0.9987 measured).
    EXPECT_NEAR(mean, 1, w == 1 ? 0.06 : 0.01) << w << "x" << h << " min " << lo << " max " << hi;
  }
  // More than 2^28 pixels is refused before anything is allocated.
  o.width = 1u << 20;
  o.height = 1u << 9;
  EXPECT_THROW(sv::render(cube, caster, sol, cam, o), std::invalid_argument);
}
