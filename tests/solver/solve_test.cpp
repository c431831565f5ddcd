// The library's whole run (solve.hpp): what the tools get from it is what tracing by hand
// gives, a resumed run equals one run, the adaptive stop reports each window, and the
// settings it cannot serve are refused once, by name.

#include "qmcrad/solver/solve.hpp"

#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "helpers.hpp"

namespace sc = qmcrad::scene;
namespace sv = qmcrad::solver;
namespace qmc = qmcrad::qmc;
using qmcrad::test::data_scene;

namespace {

sv::SolverSettings truncated(std::uint32_t bounces) {
  sv::SolverSettings s;
  s.bounces = bounces;
  s.termination = sv::Termination::Truncated;
  return s;
}

sv::SolveOptions per_triangle(std::uint64_t paths) {
  sv::SolveOptions o;
  o.paths = paths;
  o.refine.mode = sv::RefineMode::None;
  o.threads = 2;
  return o;
}

}  // namespace

TEST(Solver, GivesWhatTracingByHandGives) {
  sc::Scene cube = data_scene("cube");
  sc::make_analytic(cube, {0.5, 0.5, 0.5}, {0.5, 0.5, 0.5});
  const sc::RayCaster caster(cube);
  sv::Solver solver(cube, caster, truncated(6), per_triangle(30000));
  const sv::Solution s = solver.run();
  const sv::Solution by_hand = qmcrad::test::solve(cube, qmc::SequenceKind::Sobol, 30000, 6);
  EXPECT_TRUE(s.tallies == by_hand.tallies);
  EXPECT_EQ(s.reflected, by_hand.reflected);
  EXPECT_EQ(s.fingerprint, cube.fingerprint());
  EXPECT_EQ(s.settings.bounces, 6u);
  EXPECT_EQ(solver.report().dimensions, sv::walk_dimensions(6));
  EXPECT_THROW(solver.run(), std::logic_error);  // a solver runs once
}

TEST(Solver, AResumedRunEqualsOneRunAndTheElementMeshIsKept) {
  const sc::Scene s = data_scene("cornell-box");
  const sc::RayCaster caster(s);
  sv::SolverSettings settings;  // roulette, sobol
  settings.bounces = sv::default_walk_bounces(s.max_diffuse_reflectance(), settings.termination);
  sv::SolveOptions o;
  o.paths = 1 << 17;
  o.refine.pilot_paths = 1 << 15;
  o.threads = 2;
  sv::Solver whole(s, caster, settings, o);
  const sv::Solution one = whole.run();
  ASSERT_NE(whole.mesh(), nullptr);  // the pilot split the box
  o.paths = 1 << 16;
  sv::Solver first(s, caster, settings, o);
  sv::Solution part = first.run();
  o.paths = 1 << 17;
  sv::Solver rest(s, caster, settings, o);
  const sv::Solution resumed = rest.run(std::move(part));
  EXPECT_TRUE(resumed.tallies == one.tallies);
  EXPECT_EQ(resumed.elements, one.elements);
  EXPECT_EQ(resumed.reflected, one.reflected);
  o.paths = 1 << 15;  // fewer than the resumed solution holds
  sv::Solver fewer(s, caster, settings, o);
  EXPECT_THROW(fewer.run(resumed), sv::SettingError);
}

TEST(Solver, TheAdaptiveStopReportsEveryWindow) {
  sc::Scene cube = data_scene("cube");
  sc::make_analytic(cube, {0.5, 0.5, 0.5}, {0.5, 0.5, 0.5});
  const sc::RayCaster caster(cube);
  sv::SolveOptions o = per_triangle(1 << 20);
  o.epsilon = 2e-3;
  o.delta_n = 2000;
  o.window = 2;
  sv::Solver solver(cube, caster, truncated(6), o);
  std::vector<std::uint64_t> windows;
  const sv::Solution s = solver.run({}, [&](const sv::SolveProgress& p) {
    ASSERT_NE(p.solution, nullptr);
    windows.push_back(p.paths);
  });
  ASSERT_TRUE(solver.report().stopped_at.has_value());
  EXPECT_EQ(*solver.report().stopped_at, s.tallies.paths);
  EXPECT_LT(s.tallies.paths, o.paths);
  ASSERT_EQ(windows.size(), s.tallies.paths / o.delta_n);
  EXPECT_EQ(windows.back(), s.tallies.paths);
  EXPECT_EQ(solver.report().delta_e.size(), windows.size() - 1);
}

TEST(Solver, RefusesWhatItCannotServeByTheSettingsName) {
  const sc::Scene s = data_scene("cube");
  const sc::RayCaster caster(s);
  auto refused = [&](sv::SolverSettings settings, sv::SolveOptions o, const char* setting) {
    try {
      sv::Solver solver(s, caster, settings, o);
      ADD_FAILURE() << setting << ": accepted";
    } catch (const sv::SettingError& e) {
      EXPECT_EQ(e.setting(), setting) << e.what();
    }
  };
  sv::SolverSettings replicated = truncated(4);
  replicated.replicates = 3;  // of plain sobol
  refused(replicated, per_triangle(1000), "replicates");
  replicated.sequence = "sobol-owen";
  sv::SolveOptions refined = per_triangle(1000);
  refined.refine.mode = sv::RefineMode::Auto;  // replicates need the triangles
  refused(replicated, refined, "replicates");
  sv::SolverSettings element = truncated(4);
  element.layout = sv::Layout::Element;
  element.sequence = "lcg";
  refused(element, per_triangle(1000), "layout");
  element.sequence = "sobol";
  element.termination = sv::Termination::Hybrid;
  refused(element, per_triangle(1000), "layout");
  sv::SolverSettings points = truncated(4);
  points.sequence = "hammersley";
  sv::SolveOptions adaptive = per_triangle(1000);
  adaptive.epsilon = 1e-3;
  refused(points, adaptive, "sequence");
  sv::SolveOptions budget = per_triangle(1000);
  budget.refine.mode = sv::RefineMode::Auto;
  budget.refine.max_elements = 5;  // fewer than the cube's 12 triangles
  refused(truncated(4), budget, "max_elements");
}
