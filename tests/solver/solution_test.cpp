// The solution: its file (round trip, refusals, an element mesh), its CSV export, its
// errors against the analytic solution and a reference.

#include "qmcrad/solver/solution.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "qmcrad/qmc/error.hpp"
#include "qmcrad/scene/import.hpp"
#include "qmcrad/solver/export.hpp"
#include "qmcrad/solver/metrics.hpp"
#include "qmcrad/solver/particle.hpp"
#include "qmcrad/solver/solution_file.hpp"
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
