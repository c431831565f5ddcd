// The solution: its file (round trip, refusals, an element mesh), its CSV export, its
// errors against the analytic solution and a reference.

#include "qmcrad/solver/solution.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>

#include <gtest/gtest.h>

#include "qmcrad/qmc/error.hpp"
#include "qmcrad/scene/import.hpp"
#include "qmcrad/solver/export.hpp"
#include "qmcrad/solver/metrics.hpp"
#include "qmcrad/solver/particle.hpp"
#include "qmcrad/solver/solution_file.hpp"
#include "qmcrad/solver/solve.hpp"
#include "qmcrad/solver/walk.hpp"

#include "helpers.hpp"

namespace sc = qmcrad::scene;
namespace sv = qmcrad::solver;
namespace qmc = qmcrad::qmc;
using qmcrad::test::data_scene;
using qmcrad::test::mean_radiance;
using qmcrad::test::solve;
using qmcrad::test::truncated_series;

TEST(Solution, FileRoundTripAndRefusals) {
  const sc::Scene s = data_scene("office");
  auto sol = solve(s, qmc::SequenceKind::Sobol, 2000, 4);
  sol.settings.sequence = "sobol";
  sol.settings.bounces = 4;
  sol.seconds = 1.5;
  const auto dir = std::filesystem::temp_directory_path() / "qmcrad_solution_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "office.sol").string();
  sv::write_solution(sol, path);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  const sv::Solution back = sv::read_solution(path);
  EXPECT_TRUE(back.tallies == sol.tallies);
  EXPECT_TRUE(back.settings == sol.settings);
  EXPECT_EQ(back.reflected[17], sol.reflected[17]);
  EXPECT_EQ(back.seconds, 1.5);
  EXPECT_NO_THROW(sv::check_matches(back, s, path));
  EXPECT_THROW(sv::check_matches(back, data_scene("cube"), path), sv::SolutionError);
  // A flipped byte, a truncated file, a file of something else.
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  auto write = [&](const std::string& b) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << b;
  };
  std::string corrupt = bytes;
  corrupt[corrupt.size() / 2] ^= 0x10;
  write(corrupt);
  try {
    sv::read_solution(path);
    FAIL();
  } catch (const sv::SolutionError& e) {
    EXPECT_NE(std::string(e.what()).find("checksum"), std::string::npos) << e.what();
  }
  std::string old = bytes;
  old[8] = 1;  // the version field: a file of format 1
  write(old);
  try {
    sv::read_solution(path);
    FAIL();
  } catch (const sv::SolutionError& e) {
    EXPECT_NE(std::string(e.what()).find("version 1"), std::string::npos) << e.what();
  }
  write(bytes.substr(0, bytes.size() / 3));
  EXPECT_THROW(sv::read_solution(path), sv::SolutionError);
  write("hello");
  EXPECT_THROW(sv::read_solution(path), sv::SolutionError);
  EXPECT_THROW(sv::read_solution((dir / "missing.sol").string()), sv::SolutionError);
  std::filesystem::remove_all(dir);
}

TEST(Solution, CsvHasOneRowPerTriangle) {
  const sc::Scene s = data_scene("cube");
  const auto sol = solve(s, qmc::SequenceKind::Sobol, 1000, 3);
  const std::string csv = sv::solution_csv(sol, s);
  EXPECT_EQ(csv.rfind("triangle,area,emitted_r,emitted_g,emitted_b,reflected_r,reflected_g,reflected_b,illuminance_lux\n", 0),
            0u);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 13);
  const std::string ply = sv::solution_ply(sol, s);
  EXPECT_NE(ply.find("property float radiance_r"), std::string::npos);
  // Per-vertex display colours: what Blender and MeshLab show of a PLY.
  EXPECT_NE(ply.find("property float vertex_radiance_r"), std::string::npos);
  EXPECT_NE(ply.find("property uchar red\nproperty uchar green\nproperty uchar blue\nelement face"), std::string::npos);
}

TEST(Solution, ErrorsAgainstTheAnalyticAndAReference) {
  sc::Scene cube = data_scene("cube");
  sc::make_analytic(cube, {0.5, 0.5, 0.5}, {0.5, 0.5, 0.5});
  auto small = solve(cube, qmc::SequenceKind::Sobol, 1000, 29), large = solve(cube, qmc::SequenceKind::Sobol, 100000, 29);
  for (auto* s : {&small, &large}) {
    s->settings.analytic = true;
    s->settings.analytic_reflectance = s->settings.analytic_emission = {0.5, 0.5, 0.5};
  }
  const auto e1 = sv::solution_errors(small, nullptr), e2 = sv::solution_errors(large, nullptr);
  EXPECT_EQ(e1.triangles, 12u);
  EXPECT_LT(e2.delta_sigma, e1.delta_sigma / 20);
  // Delta sigma_w = sum d^2 |A| / (K sum|A|) (the paper's): with 12 triangles of area 1/2
  // (sum 6) that is (sum d^2 / 12) x 0.5 / 6 = delta sigma x 0.5 / 6.
  EXPECT_NEAR(e1.delta_sigma_w, e1.delta_sigma * 0.5 / 6.0, 1e-15);
  EXPECT_NEAR(e1.rmse_area, std::sqrt(e1.delta_sigma), 1e-15);  // equal areas
  EXPECT_EQ(sv::solution_errors(small, &small).delta_sigma, 0.0);
  sv::Solution plain = small;
  plain.settings.analytic = false;
  EXPECT_THROW(sv::solution_errors(plain, nullptr), sv::SolutionError);
  sv::Solution other = small;
  other.fingerprint ^= 1;
  EXPECT_THROW(sv::solution_errors(small, &other), sv::SolutionError);
}

TEST(Solution, ErrorsOfAConstructedSolutionAreTheFormulas) {
  // Four triangles of areas 1, 1, 2, 4 (and a mirror, left out), exact L = 0.5 / (1 - 0.5)
  // = 1; radiance per channel 1 + d with d = 0.1, -0.2, 0, 0.3 (same in R, G, B).
  // delta sigma = sum d^2 / K = 0.14 / 4 = 0.035; delta sigma_w = sum d^2 |A| / (K sum|A|)
  // = (0.01 + 0.04 + 0 + 0.36) / (4 x 8) = 0.0128125; area RMSE = sqrt(0.41 / 8); the max
  // error 0.3 on triangle 3.
  sv::Solution s;
  s.settings.analytic = true;
  const double d[] = {0.1, -0.2, 0, 0.3, 5};
  const double a[] = {1, 1, 2, 4, 1};
  for (int k = 0; k < 5; ++k) {
    s.emitted.push_back({0.5, 0.5, 0.5});
    s.reflected.push_back({0.5 + d[k], 0.5 + d[k], 0.5 + d[k]});
    s.area.push_back(a[k]);
    s.mirror.push_back(k == 4 ? 1 : 0);
  }
  const sv::SolutionErrors e = sv::solution_errors(s, nullptr);
  EXPECT_EQ(e.triangles, 4u);
  EXPECT_NEAR(e.delta_sigma, 0.035, 1e-15);
  EXPECT_NEAR(e.delta_sigma_w, 0.0128125, 1e-15);
  EXPECT_NEAR(e.rmse_area, std::sqrt(0.41 / 8), 1e-15);
  EXPECT_NEAR(e.max_error, 0.3, 1e-15);
  EXPECT_EQ(e.max_triangle, 3u);
  // Against a reference: the differences only.
  sv::Solution ref = s;
  ref.settings.analytic = false;
  for (auto& c : ref.reflected) c = {c.r - 0.1, c.g - 0.1, c.b - 0.1};
  EXPECT_NEAR(sv::solution_errors(s, &ref).delta_sigma, 0.01, 1e-15);
}

// The solution file holds an element mesh (format 4) as well as the scene's triangles
// (format 3, unchanged): a refined table round-trips; a damaged one, or one that leaves a
// gap or overlaps, is refused.
TEST(SolutionFile, HoldsAnElementMesh) {
  const sc::Scene s = data_scene("cube");
  sv::Solution sol = qmcrad::test::solve(s, qmc::SequenceKind::Sobol, 1000, 4);
  ASSERT_TRUE(sol.per_triangle());
  // Triangle 0 in four (level 1), its child 3 in four again (level 2); the rest whole.
  std::vector<sv::Element> elements{{0, 1, 0},      {0, 1, 1},      {0, 1, 2},     {0, 2, 0b1100},
                                    {0, 2, 0b1101}, {0, 2, 0b1110}, {0, 2, 0b1111}};
  for (std::uint32_t t = 1; t < s.triangle_count(); ++t) elements.push_back({t, 0, 0});
  sv::Solution refined = sol;
  refined.elements = elements;
  auto per_element = [&](auto& v) {
    auto copy = v;
    v.clear();
    for (const sv::Element& e : elements) v.push_back(copy[e.triangle]);
  };
  per_element(refined.emitted), per_element(refined.reflected), per_element(refined.reflected_back);
  per_element(refined.area), per_element(refined.mirror);
  const auto dir = std::filesystem::temp_directory_path() / "qmcrad_element_file_test";
  std::filesystem::create_directories(dir);
  const std::string file = (dir / "refined.sol").string();
  sv::write_solution(refined, file);
  const sv::Solution back = sv::read_solution(file);
  EXPECT_EQ(back.elements, elements);
  EXPECT_EQ(back.triangle_count(), s.triangle_count());
  EXPECT_EQ(back.reflected, refined.reflected);
  EXPECT_EQ(back.tallies, refined.tallies);
  // Every consumer reads it: the scene check, the CSV (a row per element), and errors on
  // the common refinement (the same values as the per-triangle solution: no error).
  EXPECT_NO_THROW(sv::check_matches(back, s, file));
  const std::string csv = sv::solution_csv(back, s);
  EXPECT_EQ(static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')), elements.size() + 1);
  EXPECT_EQ(csv.rfind("element,triangle,level,area,", 0), 0u);
  const sv::SolutionErrors errors = sv::solution_errors(back, &sol);
  EXPECT_EQ(errors.rmse_area, 0);
  EXPECT_EQ(errors.triangles, elements.size());

  auto refused = [&](std::vector<sv::Element> table, const std::string& what) {
    sv::Solution bad = refined;
    bad.elements = std::move(table);
    const std::size_t n = bad.elements->size();
    bad.emitted.resize(n), bad.reflected.resize(n), bad.reflected_back.resize(n), bad.area.resize(n), bad.mirror.resize(n);
    sv::write_solution(bad, file);
    try {
      sv::read_solution(file);
      ADD_FAILURE() << what << ": read";
    } catch (const sv::SolutionError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  auto gap = elements;
  gap.erase(gap.begin() + 1);  // triangle 0 loses a quarter
  refused(gap, "does not start where the one before ends");
  auto overlap = elements;
  overlap[3] = {0, 1, 3};  // a level-1 element where its children are: they overlap it
  refused(overlap, "element 4 is on triangle 0, not 1");
  auto past = elements;
  past[0].path = 4;  // a level-1 path has one base-4 digit
  refused(past, "has a path past its level");
  auto missing = elements;
  missing.erase(missing.begin() + 7 + 4);  // triangle 5 has no element
  refused(missing, "element 11 is on triangle 6, not 5");
  auto unfinished = elements;
  unfinished.back() = {11, 1, 0};  // a quarter of the last triangle
  refused(unfinished, "the elements do not cover the 12 triangles");
  std::filesystem::remove_all(dir);
}

namespace {

// The largest jump of a linear reconstruction across the T-junctions of an element mesh:
// per element edge (a, b), each vertex found at its midpoint (and again on the halves)
// that is not a corner of the element, |value - (value_a + value_b) / 2| in the largest
// channel, over the largest value. The vertices are found by position (to 1e-9 of the
// scene) and plane here, independently of smooth_radiance's own search. count: how many.
double t_junction_jump(const sv::SmoothRadiance& sm, const std::vector<sv::Element>& elements, const sc::Scene& s,
                       std::size_t* count) {
  const double q = 1e-9 * s.bounds().diagonal();
  std::map<std::array<long long, 3>, std::vector<std::uint32_t>> at;
  for (std::uint32_t v = 0; v < sm.positions.size(); ++v)
    at[{std::llround(sm.positions[v].x / q), std::llround(sm.positions[v].y / q), std::llround(sm.positions[v].z / q)}].push_back(
        v);
  double peak = 0, jump = 0;
  for (const sc::Color& c : sm.values) peak = std::max({peak, c.r, c.g, c.b});
  *count = 0;
  for (std::size_t i = 0; i < elements.size(); ++i)
    for (unsigned k = 0; k < 3; ++k) {
      std::vector<std::pair<std::uint32_t, std::uint32_t>> edges{{sm.corners[i][k], sm.corners[i][(k + 1) % 3]}};
      while (!edges.empty()) {
        const auto [a, b] = edges.back();
        edges.pop_back();
        const sc::Vec3 m = 0.5 * (sm.positions[a] + sm.positions[b]);
        const auto it = at.find({std::llround(m.x / q), std::llround(m.y / q), std::llround(m.z / q)});
        if (it == at.end()) continue;
        for (std::uint32_t v : it->second) {
          // A vertex of the same plane and material as the element's triangle.
          bool same_plane = false;
          for (std::size_t j = 0; j < elements.size() && !same_plane; ++j)
            for (unsigned c = 0; c < 3; ++c)
              if (sm.corners[j][c] == v &&
                  sc::dot(s.normal()[elements[j].triangle], s.normal()[elements[i].triangle]) > 1 - 1e-9 &&
                  s.triangle_material()[elements[j].triangle] == s.triangle_material()[elements[i].triangle])
                same_plane = true;
          if (!same_plane) continue;
          ++*count;
          const sc::Color lerp = 0.5 * (sm.values[a] + sm.values[b]), d = sm.values[v] - lerp;
          jump = std::max({jump, std::abs(d.r), std::abs(d.g), std::abs(d.b)});
          edges.push_back({a, v});
          edges.push_back({v, b});
        }
      }
    }
  return peak > 0 ? jump / peak : jump;
}

}  // namespace

TEST(SmoothRadiance, TJunctionsTakeWhatTheCoarseEdgeInterpolates) {
  // A unit square of two triangles; triangle 0 split once (its four children L_A = 3),
  // triangle 1 whole (L_A = 1). The children's corner at the diagonal's midpoint lies on
  // triangle 1's edge: it takes the mean of the diagonal's ends (each (3/8 + 1/2) / (5/8) =
  // 1.4, the area-weighted mean of the elements there), not the children's 3.
  sc::SceneDescription s_d;
  s_d.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  s_d.triangles = {{0, 1, 2}, {0, 2, 3}};
  s_d.materials = {{"grey", sc::MaterialKind::Diffuse, {0.5, 0.5, 0.5}, {}}};
  s_d.triangle_material = {0, 0};
  sc::Scene s(std::move(s_d));
  sv::Solution sol;
  sol.elements = std::vector<sv::Element>{{0, 1, 0}, {0, 1, 1}, {0, 1, 2}, {0, 1, 3}, {1, 0, 0}};
  sol.emitted.assign(5, {});
  sol.reflected = {{3, 3, 3}, {3, 3, 3}, {3, 3, 3}, {3, 3, 3}, {1, 1, 1}};
  sol.reflected_back.assign(5, {});
  sol.area = {0.125, 0.125, 0.125, 0.125, 0.5};
  const sv::SmoothRadiance sm = sv::smooth_radiance(sol, s);
  auto value_at = [&](sc::Vec3 p) {
    for (std::size_t v = 0; v < sm.positions.size(); ++v)
      if (sc::length(sm.positions[v] - p) < 1e-12) return sm.values[v].g;
    return -1.0;
  };
  EXPECT_NEAR(value_at({0, 0, 0}), 1.4, 1e-12);
  EXPECT_NEAR(value_at({1, 1, 0}), 1.4, 1e-12);
  EXPECT_NEAR(value_at({0.5, 0.5, 0}), 1.4, 1e-12);  // 3 without the constraint
  EXPECT_NEAR(value_at({0.5, 0, 0}), 3.0, 1e-12);    // inside triangle 0's split: its own mean
  std::size_t n = 0;
  EXPECT_EQ(t_junction_jump(sm, *sol.elements, s, &n), 0.0);
  EXPECT_EQ(n, 1u);
}

TEST(SmoothRadiance, TheRefinedCornellBoxIsContinuousAcrossItsTJunctions) {
  // The pilot refines the box unevenly (the floor by the blocks, the light's surroundings):
  // 155 T-junctions on 871 elements. Each T-vertex's value equals its coarse edge's interpolation
  // to rounding (values of order 1: 1e-12 of the largest).
  const sc::Scene s = qmcrad::test::data_scene("cornell-box");
  const sc::RayCaster caster(s);
  sv::SolverSettings settings;
  settings.bounces = sv::default_walk_bounces(s.max_diffuse_reflectance(), settings.termination);
  sv::SolveOptions o;
  o.paths = 1 << 19;
  o.refine.pilot_paths = 1 << 19;
  o.threads = 2;
  sv::Solver solver(s, caster, settings, o);
  const sv::Solution sol = solver.run();
  ASSERT_TRUE(sol.elements.has_value());
  const sv::SmoothRadiance sm = sv::smooth_radiance(sol, s);
  std::size_t n = 0;
  EXPECT_LT(t_junction_jump(sm, *sol.elements, s, &n), 1e-12);  // 6.7e-3 without the constraint
  EXPECT_GT(n, 100u);                                           // 155 on 871 elements
}
