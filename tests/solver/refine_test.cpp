// The refinement of the element mesh (refine.hpp): the pilot's cells are exact and do not
// depend on threads or on how the paths are split; added into a mesh they equal a pass
// over that mesh; a shadow gets fine and the budget holds; uniform light stays whole and
// the furnace is exact per element in hard rooms.
#include "qmcrad/solver/refine.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <utility>

#include <gtest/gtest.h>

#include "qmcrad/scene/validate.hpp"
#include "qmcrad/solver/metrics.hpp"

#include "helpers.hpp"

namespace sc = qmcrad::scene;
namespace sv = qmcrad::solver;
namespace qmc = qmcrad::qmc;
using qmcrad::test::data_scene;

namespace {

struct Piloted {
  sv::Pilot pilot;
  sv::TallyTotals counts;
};

Piloted pilot_of(const sv::ParticlePass& pass, const qmc::Sequence& seq, std::uint32_t bounces, std::uint64_t first,
                 std::uint64_t paths, unsigned threads, unsigned depth, bool by_area = true,
                 sv::Termination termination = sv::Termination::Roulette) {
  Piloted p;
  p.pilot.depth = depth;
  if (by_area) p.pilot.triangle_depth = sv::pilot_depths(pass.scene(), depth);
  pass.trace_pilot(seq, {bounces, termination}, first, paths, threads, p.counts, p.pilot);
  return p;
}

}  // namespace

TEST(Refine, ParsesItsModes) {
  EXPECT_EQ(sv::parse_refine("auto").mode, sv::RefineMode::Auto);
  EXPECT_EQ(sv::parse_refine("none").mode, sv::RefineMode::None);
  const sv::RefineOptions u = sv::parse_refine("uniform:3");
  EXPECT_EQ(u.mode, sv::RefineMode::Uniform);
  EXPECT_EQ(u.level, 3);
  EXPECT_EQ(sv::refine_name(u), "uniform:3");
  for (const char* bad : {"", "uniform", "uniform:", "uniform:32", "uniform:-1", "uniform:3x", "Auto", "uniform:123"})
    EXPECT_THROW(sv::parse_refine(bad), std::invalid_argument) << bad;
}

TEST(Refine, PilotCellsAreExactForAnyThreadsAndSplit) {
  const sc::Scene s = data_scene("cornell-box");
  const sc::RayCaster caster(s);
  const sv::ParticlePass pass(s, caster);
  const std::uint32_t bounces = 8;
  const qmc::Sequence seq = sv::walk_sequence("sobol", sv::walk_dimensions(bounces), 0, 30000);
  const Piloted one = pilot_of(pass, seq, bounces, 0, 30000, 1, 6);
  const Piloted two = pilot_of(pass, seq, bounces, 0, 30000, 2, 6);
  EXPECT_EQ(one.pilot, two.pilot);
  EXPECT_EQ(one.counts, two.counts);
  // Two ranges merged equal one.
  Piloted split = pilot_of(pass, seq, bounces, 0, 11111, 2, 6);
  pass.trace_pilot(seq, {bounces}, 11111, 30000 - 11111, 2, split.counts, split.pilot);
  EXPECT_EQ(split.pilot, one.pilot);
  EXPECT_EQ(split.counts, one.counts);
  EXPECT_TRUE(std::is_sorted(one.pilot.cells.begin(), one.pilot.cells.end(),
                             [](const sv::PilotCell& a, const sv::PilotCell& b) { return a.key < b.key; }));
  // Sparse cells (sorted raw deposits, what scenes past the dense limit use) are the same.
  Piloted sparse;
  sparse.pilot.depth = 6;
  sparse.pilot.triangle_depth = one.pilot.triangle_depth;
  sparse.pilot.dense_bytes = 0;
  pass.trace_pilot(seq, {bounces}, 0, 30000, 2, sparse.counts, sparse.pilot);
  EXPECT_EQ(sparse.pilot, one.pilot);
  EXPECT_EQ(sparse.counts, one.counts);
}

TEST(Refine, PilotAddedIntoAMeshEqualsAPassOverIt) {
  // Exact integers: the pilot's cells, each added into the element that holds it, give
  // the very tallies a pass over the mesh gives for the same paths (one-sided and
  // two-sided scenes, elements coarser than the cells and as fine).
  for (const char* name : {"cornell-box", "teapot-box", "cube"}) {
    sc::Scene s = data_scene(name);
    if (std::string(name) == "cube") sc::make_analytic(s, {0.5, 0.5, 0.5}, {0.5, 0.5, 0.5});
    const sc::RayCaster caster(s);
    const sv::ParticlePass plain(s, caster);
    const std::uint32_t bounces = 6;
    const qmc::Sequence seq = sv::walk_sequence("sobol", sv::walk_dimensions(bounces), 0, 20000);
    const bool cube = std::string(name) == "cube";
    // Every triangle's cells at the same depth (the teapot's small triangles would get
    // shallower cells by area, and a mesh finer than those is refused, as below).
    Piloted p = pilot_of(plain, seq, bounces, 0, 20000, 2, cube ? 6 : 3, false);
    // Level 6, as fine as the cells, on the cube only (the others would be 10^5-10^6 elements).
    std::vector<std::uint8_t> levels{0, 2, 3};
    if (cube) levels.push_back(6);
    for (const std::uint8_t level : levels) {
      const sv::ElementMesh mesh = sv::ElementMesh::uniform(s.triangle_count(), level);
      const sv::ParticlePass fine(s, caster, &mesh);
      sv::Tallies direct, rebinned;
      static_cast<sv::TallyTotals&>(rebinned) = p.counts;  // the pilot's totals; add_pilot adds its cells
      fine.trace(seq, {bounces}, 0, 20000, 2, direct);
      sv::add_pilot(s, mesh, p.pilot, rebinned);
      EXPECT_EQ(rebinned, direct) << name << " level " << int{level};
    }
    const sv::ElementMesh too_fine = sv::ElementMesh::uniform(s.triangle_count(), cube ? 7 : 4);
    sv::Tallies t;
    EXPECT_THROW(sv::add_pilot(s, too_fine, p.pilot, t), std::invalid_argument);
  }
}

TEST(Refine, AShadowGetsFineAndTheBudgetHolds) {
  const sc::Scene s = data_scene("cornell-box");
  const sc::RayCaster caster(s);
  const sv::ParticlePass plain(s, caster);
  const std::uint32_t bounces = 10;
  const qmc::Sequence seq = sv::walk_sequence("sobol", sv::walk_dimensions(bounces), 0, 1 << 17);
  // Truncated walks (the library's default until #27): the figures below were set on their pilot.
  const Piloted p = pilot_of(plain, seq, bounces, 0, 1 << 17, 2, 6, true, sv::Termination::Truncated);
  sv::RefineOptions o;
  const sv::ElementMesh mesh = sv::refine_elements(s, plain.total_power(), p.pilot, o);
  // The floor (material white, normal +y, at y = 0) around the blocks is refined; the
  // light (uniform: it receives little, and evenly) is not split deeply.
  std::size_t floor = 0;
  for (std::uint32_t t = 0; t < s.triangle_count(); ++t)
    if (s.normal()[t].y > 0.99 && s.vertex(t, 0).y < 1e-6) floor += mesh.first(t + 1) - mesh.first(t);
  EXPECT_GT(floor, 50u);
  EXPECT_GT(mesh.size(), 200u);
  for (const std::uint64_t budget : {std::uint64_t{46}, std::uint64_t{100}, std::uint64_t{300}}) {
    o.max_elements = budget;
    sv::RefineReport report;
    const sv::ElementMesh small = sv::refine_elements(s, plain.total_power(), p.pilot, o, &report);
    EXPECT_LE(small.size(), budget);
    EXPECT_GT(report.lambda, 0);
    // The budget is used, not left idle: within a few splits (3 elements each) of it.
    EXPECT_GE(small.size() + 12, budget) << budget;
  }
  o.max_elements = 45;
  EXPECT_THROW(sv::refine_elements(s, plain.total_power(), p.pilot, o), std::invalid_argument);
}

TEST(Refine, ErrorsOnTheCommonRefinement) {
  // Two solutions of one triangle on different meshes: the area-weighted RMSE over the
  // pieces of their common refinement.
  sv::Solution a, b;
  a.settings.analytic = b.settings.analytic = false;
  a.elements = std::vector<sv::Element>{{0, 1, 0}, {0, 1, 1}, {0, 1, 2}, {0, 1, 3}};
  b.elements = std::vector<sv::Element>{{0, 0, 0}};
  for (sv::Solution* s : {&a, &b}) {
    const std::size_t n = s->elements->size();
    s->emitted.assign(n, {});
    s->reflected_back.assign(n, {});
    s->mirror.assign(n, 0);
    s->area.assign(n, 4.0 / static_cast<double>(n));
  }
  a.reflected = {{1, 1, 1}, {2, 2, 2}, {3, 3, 3}, {4, 4, 4}};
  b.reflected = {{2, 2, 2}};
  const sv::SolutionErrors e = sv::solution_errors(a, &b);
  EXPECT_EQ(e.triangles, 4u);
  // Differences -1, 0, 1, 2 on equal areas: mean square 6/4.
  EXPECT_DOUBLE_EQ(e.rmse_area, std::sqrt(6.0 / 4));
  const sv::SolutionErrors r = sv::solution_errors(b, &a);
  EXPECT_DOUBLE_EQ(r.rmse_area, e.rmse_area);
}

namespace {

// The refined pipeline of qmcrad-preprocess on a scene: pilot, mesh, the pilot's cells
// into it, the rest of the paths over it.
sv::Solution refined_solution(const sc::Scene& s, std::uint32_t bounces, std::uint64_t pilot_paths, std::uint64_t paths,
                              sv::ElementMesh& mesh, const sv::ElementMesh* given = nullptr) {
  const sc::RayCaster caster(s);
  const sv::ParticlePass plain(s, caster);
  const qmc::Sequence seq = sv::walk_sequence("sobol", sv::walk_dimensions(bounces), 0, paths);
  Piloted p = pilot_of(plain, seq, bounces, 0, pilot_paths, 2, 6);
  mesh = given ? *given : sv::refine_elements(s, plain.total_power(), p.pilot, sv::RefineOptions{});
  sv::Solution sol;
  static_cast<sv::TallyTotals&>(sol.tallies) = p.counts;  // the pilot's totals; add_pilot adds its cells
  sv::add_pilot(s, mesh, p.pilot, sol.tallies);
  const sv::ParticlePass fine(s, caster, &mesh);
  fine.trace(seq, {bounces}, pilot_paths, paths - pilot_paths, 2, sol.tallies);
  sol.total_power = fine.total_power();
  sol.compute_radiance(s, mesh);
  return sol;
}

// Triangle (a, b, c) wound so that its normal points to the side where inside() holds.
void add_facing(sc::SceneDescription& s, sc::Vec3 a, sc::Vec3 b, sc::Vec3 c, const std::function<bool(sc::Vec3)>& inside) {
  const sc::Vec3 n = sc::cross(b - a, c - a);
  const sc::Vec3 centre = (1.0 / 3) * (a + b + c);
  const sc::Vec3 probe = centre + (1e-3 / sc::length(n)) * n;
  auto index = [&](sc::Vec3 p) {  // shared vertices: the room must be closed by its edges
    for (std::size_t i = 0; i < s.vertices.size(); ++i)
      if (s.vertices[i] == p) return static_cast<std::uint32_t>(i);
    s.vertices.push_back(p);
    return static_cast<std::uint32_t>(s.vertices.size() - 1);
  };
  const std::uint32_t ia = index(a), ib = index(b), ic = index(c);
  if (inside(probe))
    s.triangles.push_back({ia, ib, ic});
  else
    s.triangles.push_back({ia, ic, ib});
  s.triangle_material.push_back(0);
  s.two_sided.push_back(0);
}

// An L-shaped room (non-convex), 1 m high, over three unit squares of the floor plane x-z
// ((0..2, 0..1) and (0..1, 1..2)); every face a unit quad of two triangles (no T-junction),
// facing in.
sc::Scene l_shaped_room() {
  sc::SceneDescription s;
  s.materials.push_back({});
  s.materials[0].name = "white";
  const double px[8] = {0, 1, 2, 2, 1, 1, 0, 0}, pz[8] = {0, 0, 0, 1, 1, 2, 2, 1};
  auto inside = [](sc::Vec3 p) {
    const bool plan = (p.x > 0 && p.x < 2 && p.z > 0 && p.z < 1) || (p.x > 0 && p.x < 1 && p.z > 0 && p.z < 2);
    return plan && p.y > 0 && p.y < 1;
  };
  for (int k = 0; k < 8; ++k) {  // walls
    const int j = (k + 1) % 8;
    const sc::Vec3 a{px[k], 0, pz[k]}, b{px[j], 0, pz[j]}, c{px[j], 1, pz[j]}, d{px[k], 1, pz[k]};
    add_facing(s, a, b, c, inside), add_facing(s, a, c, d, inside);
  }
  for (const double y : {0.0, 1.0}) {  // floor and ceiling: the three squares, two triangles each
    const sc::Vec3 q[3][4] = {{{0, y, 0}, {1, y, 0}, {1, y, 1}, {0, y, 1}},
                              {{1, y, 0}, {2, y, 0}, {2, y, 1}, {1, y, 1}},
                              {{0, y, 1}, {1, y, 1}, {1, y, 2}, {0, y, 2}}};
    for (const auto& r : q) add_facing(s, r[0], r[1], r[2], inside), add_facing(s, r[0], r[2], r[3], inside);
  }
  sc::Scene room(std::move(s));
  sc::make_analytic(room, {0.5, 0.5, 0.5}, {0.5, 0.5, 0.5});
  return room;
}

}  // namespace

TEST(Refine, TheFurnaceIsExactPerElementInHardRooms) {
  // Closed rooms under --analytic (exact L = 1 everywhere, up to the truncation, so no
  // variation is real: children agree within their noise and merge back): the cube, a
  // non-convex L-shaped room, the cube with one wall a mirror, the cube 10^5 m from the
  // origin. On a uniform level-2 mesh every element is within noise of 1; the auto mesh,
  // where nothing varies, stays (nearly) whole and is exact too.
  std::vector<std::pair<std::string, sc::Scene>> rooms;
  {
    sc::Scene cube = data_scene("cube");
    sc::make_analytic(cube, {0.5, 0.5, 0.5}, {0.5, 0.5, 0.5});
    rooms.emplace_back("cube", std::move(cube));
  }
  rooms.emplace_back("l-shaped", l_shaped_room());
  {
    const sc::Scene base = data_scene("cube");
    sc::Material mirror;
    mirror.name = "mirror";
    mirror.kind = sc::MaterialKind::Mirror;
    mirror.reflectance = {1, 1, 1};
    sc::SceneDescription d = base.description();
    d.materials.push_back(mirror);
    for (std::size_t t = 0; t < base.triangle_count(); ++t)
      if (base.normal()[t].x > 0.99) d.triangle_material[t] = static_cast<std::uint32_t>(d.materials.size() - 1);
    sc::Scene cube(std::move(d));
    sc::make_analytic(cube, {0.5, 0.5, 0.5}, {0.5, 0.5, 0.5});
    rooms.emplace_back("mirror wall", std::move(cube));
  }
  {
    sc::SceneDescription d = data_scene("cube").description();
    for (auto& v : d.vertices) v = v + sc::Vec3{1e5, -1e5, 1e5};
    sc::Scene cube(std::move(d));
    sc::make_analytic(cube, {0.5, 0.5, 0.5}, {0.5, 0.5, 0.5});
    rooms.emplace_back("far cube", std::move(cube));
  }
  const std::uint32_t bounces = 14;
  const double exact = qmcrad::test::truncated_series(0.5, 0.5, bounces);
  for (auto& [name, s] : rooms) {
    ASSERT_TRUE(sc::validate(s).closed) << name;
    sv::ElementMesh mesh = sv::ElementMesh::whole(s.triangle_count());
    const sv::ElementMesh uniform = sv::ElementMesh::uniform(s.triangle_count(), 2);
    for (const bool automatic : {false, true}) {
      const sv::Solution sol = refined_solution(s, bounces, 1 << 16, 1 << 18, mesh, automatic ? nullptr : &uniform);
      EXPECT_EQ(sol.tallies.back_face_hits, 0u) << name;
      EXPECT_EQ(sol.tallies.escaped, (std::array<sv::Tally, 3>{})) << name;
      if (automatic) {
        EXPECT_LE(mesh.size(), s.triangle_count() + 12) << name;
      }
      double worst = 0;
      for (std::size_t i = 0; i < mesh.size(); ++i) {
        if (sol.mirror[i]) continue;
        worst = std::max(worst, std::abs(sol.emitted[i].r + sol.reflected[i].r - exact));
      }
      // 2^18 Sobol paths: the worst level-2 element is 1.4-1.6% off in the cubes and 3.1%
      // in the L-room (448 elements over 2.3x the area: fewer hits each); the whole
      // triangles of auto 0.1-0.4%. 4% is that noise with a margin, while a deposit in the
      // wrong element (a quarter of the area) or a lost particle is off by tens of percent.
      EXPECT_LT(worst, 0.04) << name << (automatic ? " auto" : " uniform:2");
    }
  }
}

TEST(Refine, ThePilotWalksTheRunsWalk) {
  // The pilot's paths are walks of the run's kind (a discrete run's pilot plays roulette:
  // its cells are not elements), 2^19 of them by default for truncated walks and 2^21
  // for the others; a run of fewer paths is all pilot.
  EXPECT_EQ(sv::pilot_paths_for(sv::Termination::Truncated), 1u << 19);
  for (const auto t : {sv::Termination::Roulette, sv::Termination::Hybrid, sv::Termination::Discrete})
    EXPECT_EQ(sv::pilot_paths_for(t), 1u << 21);
  sc::Scene cube = data_scene("cube");
  sc::make_analytic(cube, {0.5, 0.5, 0.5}, {0.5, 0.5, 0.5});
  const sc::RayCaster caster(cube);
  const sv::ParticlePass plain(cube, caster);
  const std::uint32_t m = sv::default_bounces(0.5);
  const qmc::Sequence seq = sv::walk_sequence("sobol", sv::walk_dimensions(m, true), 0, 8192);
  sv::RefineOptions o;  // auto, the default pilot
  std::uint64_t rays[3] = {};
  int k = 0;
  for (const auto t : {sv::Termination::Truncated, sv::Termination::Roulette, sv::Termination::Discrete}) {
    const sv::Refined r = sv::pilot_and_refine(plain, seq, {m, t}, 8192, 2, o);
    EXPECT_EQ(r.report.pilot_paths, 8192u);
    EXPECT_EQ(r.tallies.paths, 8192u);
    rays[k++] = r.tallies.rays;
  }
  EXPECT_EQ(rays[0], 8192u * (m + 1));                       // truncated: every segment
  EXPECT_NEAR(static_cast<double>(rays[1]) / 8192, 2, 0.1);  // roulette at rho = 1/2: 1 / (1 - rho) rays
  EXPECT_EQ(rays[2], rays[1]);                               // the discrete run's pilot is that roulette
}
