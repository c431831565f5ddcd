// The particle pass's element layout (array-RQMC per element, particle.hpp's Layout::Element).
#include <algorithm>
#include <bit>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "qmcrad/solver/elements.hpp"
#include "qmcrad/solver/solution_file.hpp"

#include "../../libsolver/src/radix_sort.hpp"  // internal: the layout's sort
#include "helpers.hpp"

namespace sc = qmcrad::scene;
namespace sv = qmcrad::solver;
namespace qmc = qmcrad::qmc;
using qmcrad::test::data_scene;
using qmcrad::test::mean_radiance;

namespace {

// Paths [first, first + n) of kind in the element layout into tallies (a fresh pass).
sv::Tallies trace_elements(const sc::Scene& s, qmc::SequenceKind kind, std::uint64_t first, std::uint64_t n,
                           std::uint32_t bounces, unsigned threads, sv::Termination termination = sv::Termination::Roulette,
                           std::uint64_t seed = 0, const sv::ElementMesh* mesh = nullptr) {
  const sc::RayCaster caster(s);
  const sv::ParticlePass pass(s, caster, mesh);
  const qmc::Sequence seq({.kind = kind,
                           .dims = sv::walk_dimensions(bounces),
                           .seed = seed,
                           .points = first + n,
                           .padding = qmc::Padding::ScrambledSobol});
  sv::WalkOptions walk{bounces, termination};
  walk.layout = sv::Layout::Element;
  sv::Tallies t;
  pass.trace(seq, walk, first, n, threads, t);
  return t;
}

sv::Solution solution_of(const sc::Scene& s, sv::Tallies t) {
  const sc::RayCaster caster(s);
  const sv::ParticlePass pass(s, caster);
  sv::Solution sol;
  sol.fingerprint = s.fingerprint();
  sol.total_power = pass.total_power();
  sol.tallies = std::move(t);
  sol.compute_radiance(s);
  return sol;
}

}  // namespace

TEST(ElementLayout, TheSameTalliesForAnyThreadCount) {
  // The mirror box: mirrors are cast again within a generation, diffuse hits sorted.
  const sc::Scene s = data_scene("cornell-box-mirror");
  const sv::Tallies one = trace_elements(s, qmc::SequenceKind::SobolOwen, 0, 20000, 12, 1, sv::Termination::Roulette, 3);
  EXPECT_TRUE(one == trace_elements(s, qmc::SequenceKind::SobolOwen, 0, 20000, 12, 2, sv::Termination::Roulette, 3));
  EXPECT_TRUE(one == trace_elements(s, qmc::SequenceKind::SobolOwen, 0, 20000, 12, 3, sv::Termination::Roulette, 3));
  const sv::Tallies t1 = trace_elements(s, qmc::SequenceKind::Sobol, 0, 5000, 6, 1, sv::Termination::Truncated);
  EXPECT_TRUE(t1 == trace_elements(s, qmc::SequenceKind::Sobol, 0, 5000, 6, 4, sv::Termination::Truncated));
  // Not the path layout's tallies (the bounces take other numbers), the same births.
  const auto path = qmcrad::test::solve(s, qmc::SequenceKind::SobolOwen, 20000, 12, 2, sv::Termination::Roulette, 3);
  EXPECT_FALSE(one == path.tallies);
  EXPECT_TRUE(one.emitted == path.tallies.emitted);
  EXPECT_EQ(one.paths, 20000u);
}

TEST(ElementLayout, EnergyIsConservedExactly) {
  for (const char* name : {"cornell-box", "cornell-box-mirror", "living-room"}) {
    const sc::Scene s = data_scene(name);
    for (const auto termination : {sv::Termination::Roulette, sv::Termination::Truncated}) {
      const sv::Tallies t = trace_elements(s, qmc::SequenceKind::Sobol, 0, 4000, 6, 2, termination);
      for (std::size_t c = 0; c < 3; ++c)
        EXPECT_TRUE(t.emitted[c] == t.absorbed[c] + t.escaped[c] + t.truncated[c]) << name << " channel " << c;
    }
  }
}

TEST(ElementLayout, TheFurnaceOnAverageAndPerElement) {
  // rho = 1/2, L0 = 1/2: L = 1 everywhere. Owen-scrambled Sobol at 2^16 paths: roulette's
  // mean is off by about 1/sqrt(2 x 2^16) relative at most (MC's spread; 1e-2 is over 3
  // of it); per element of the 4 x 4 cube (192 elements, about 700 hits each) 0.1 is
  // over 4 times MC's relative spread of 1/sqrt(700) x 0.5 (L's reflected half).
  sc::Scene cube = data_scene("cube");
  sc::make_analytic(cube, {0.5, 0.5, 0.5}, {0.5, 0.5, 0.5});
  const sv::ElementMesh mesh = sv::ElementMesh::uniform(cube.triangle_count(), 2);
  const sv::Tallies t =
      trace_elements(cube, qmc::SequenceKind::SobolOwen, 0, 1 << 16, 52, 2, sv::Termination::Roulette, 7, &mesh);
  ASSERT_EQ(t.incoming.size(), 192u);
  // Radiance per element: L0 + rho x (incoming power) / (pi x area); each path carries
  // S / N, S = pi x L0 x area (6 m^2), so L = L0 + rho L0 x 6 x units / (N x 2^60 x element area).
  const double units_per_path = sv::kPowerScale;
  double mean = 0, worst = 0;
  for (std::size_t e = 0; e < 192; ++e) {
    const double power = static_cast<double>(t.incoming[e][0]) / units_per_path / (1 << 16);
    const double l = 0.5 + 0.5 * 0.5 * 6.0 * power / (6.0 / 192);
    mean += l / 192;
    worst = std::max(worst, std::abs(l - 1));
  }
  EXPECT_NEAR(mean, 1.0, 1e-2);
  EXPECT_LT(worst, 0.1);
  // The truncated walk's tallies hold T^0 .. T^M: their mean is 1 - 2^-(M+2) in the furnace.
  const sv::Solution sol =
      solution_of(cube, trace_elements(cube, qmc::SequenceKind::SobolOwen, 0, 1 << 14, 8, 2, sv::Termination::Truncated, 7));
  EXPECT_NEAR(mean_radiance(cube, sol).r, 1.0 - std::pow(0.5, 10), 5e-3);  // the noise of 2^14 truncated paths
}

TEST(ElementLayout, ArraysSplitAtTheirBoundsAddUp) {
  // Paths [0, 2^20 + 4096) at once equal [0, 2^20) and then [2^20, 2^20 + 4096): the
  // second array's walk does not depend on the first's.
  sc::Scene cube = data_scene("cube");
  sc::make_analytic(cube, {0.5, 0.5, 0.5}, {0.5, 0.5, 0.5});
  const std::uint64_t n = sv::kArrayPaths + 4096;
  const sv::Tallies all = trace_elements(cube, qmc::SequenceKind::Sobol, 0, n, 8, 2);
  sv::Tallies parts = trace_elements(cube, qmc::SequenceKind::Sobol, 0, sv::kArrayPaths, 8, 2);
  parts += trace_elements(cube, qmc::SequenceKind::Sobol, sv::kArrayPaths, 4096, 8, 1);
  EXPECT_TRUE(all == parts);
}

TEST(ElementLayout, RefusesWalksItDoesNotWalk) {
  const sc::Scene s = data_scene("cube");
  EXPECT_THROW(trace_elements(s, qmc::SequenceKind::Sobol, 0, 10, 6, 1, sv::Termination::Hybrid), std::invalid_argument);
  EXPECT_THROW(trace_elements(s, qmc::SequenceKind::Sobol, 0, 10, 6, 1, sv::Termination::Discrete), std::invalid_argument);
  EXPECT_THROW(trace_elements(s, qmc::SequenceKind::Lcg, 0, 10, 6, 1), std::invalid_argument);
  EXPECT_EQ(sv::parse_layout("element"), sv::Layout::Element);
  EXPECT_EQ(sv::layout_name(sv::Layout::Path), "path");
  EXPECT_THROW(sv::parse_layout("elements"), std::invalid_argument);
}

TEST(ElementLayout, TheSolutionFileKeepsTheLayout) {
  const sc::Scene s = data_scene("cube");
  sv::Solution sol = solution_of(s, trace_elements(s, qmc::SequenceKind::Sobol, 0, 100, 6, 1));
  sol.settings.layout = sv::Layout::Element;
  const std::string path = ::testing::TempDir() + "element_layout.sol";
  sv::write_solution(sol, path);
  EXPECT_EQ(sv::read_solution(path).settings.layout, sv::Layout::Element);
  sol.settings.layout = sv::Layout::Path;
  sv::write_solution(sol, path);
  EXPECT_EQ(sv::read_solution(path).settings.layout, sv::Layout::Path);
}

TEST(ElementLayout, FewHitsASurfaceStayUnbiased) {
  // 3072 elements and 2048 paths: most elements get one hit or none a generation, so each
  // run takes the first point of its block. Were the blocks of an unrandomised kind the
  // same for every surface, that would be plain Sobol's point 0 everywhere: it survives
  // every roulette (u = 0 < q) along the normal. Hashed blocks keep the roulette's
  // survival at rho: about 2 rays a path (spread sqrt(2 / 2048) = 0.03; 0.1 is 3 of it).
  sc::Scene cube = data_scene("cube");
  sc::make_analytic(cube, {0.5, 0.5, 0.5}, {0.5, 0.5, 0.5});
  const sv::ElementMesh mesh = sv::ElementMesh::uniform(cube.triangle_count(), 4);
  for (const auto kind : {qmc::SequenceKind::Sobol, qmc::SequenceKind::Halton, qmc::SequenceKind::SobolOwen}) {
    const sv::Tallies t = trace_elements(cube, kind, 0, 2048, 52, 2, sv::Termination::Roulette, 0, &mesh);
    EXPECT_NEAR(static_cast<double>(t.rays) / 2048.0, 2.0, 0.1) << static_cast<int>(kind);
  }
}

TEST(ElementLayout, TheRadixSortGivesTheComparisonSortsOrder) {
  // The layout's two sorts: (curve position << 32) | walker, and (a coordinate's double bits
  // to 32 mantissa bits << 20) | point, each filled in increasing order of its low field.
  // Sizes either side of the comparison sort's cut-off, few distinct digits (ties, passes
  // skipped) and many.
  std::mt19937_64 rng(5);
  std::vector<std::uint64_t> scratch;
  for (const std::size_t n : {0u, 1u, 255u, 256u, 257u, 5000u, 70000u})
    for (const unsigned spread : {1u, 7u, 1u << 20}) {
      std::vector<std::uint64_t> curve(n), rank(n);
      std::uniform_int_distribution<std::uint64_t> cell(0, spread - 1);
      std::uniform_real_distribution<double> u(0, 1);
      for (std::size_t k = 0; k < n; ++k) {
        curve[k] = (cell(rng) << 32) | (3 * k + 1);
        const double x = spread == 1 ? 0.5 : spread == 7 ? static_cast<double>(cell(rng)) / 8 : u(rng) * u(rng);
        rank[k] = (std::bit_cast<std::uint64_t>(x) >> 20 << 20) | k;
      }
      for (auto* keys : {&curve, &rank}) {
        std::vector<std::uint64_t> want = *keys;
        std::sort(want.begin(), want.end());
        if (keys == &curve)
          sv::detail::sort_by_bits(*keys, 32, 20, scratch);
        else
          sv::detail::sort_by_bits(*keys, 20, 44, scratch);
        ASSERT_EQ(*keys, want) << n << " values, spread " << spread;
      }
    }
}
