// Clusters of whole triangles (cluster.hpp): the rule on given weights, then in a solution.

#include "qmcrad/solver/cluster.hpp"

#include <cmath>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "qmcrad/solver/photometry.hpp"
#include "qmcrad/solver/solution.hpp"
#include "qmcrad/solver/solution_file.hpp"

#include "helpers.hpp"
#include "scene_builders.hpp"

namespace sc = qmcrad::scene;
namespace sv = qmcrad::solver;
namespace qmc = qmcrad::qmc;
using qmcrad::test::closed_room;
using qmcrad::test::floor_scene;

namespace {

sv::ClusterInput input_of(const sc::Scene& s, double hits_each) {
  sv::ClusterInput in;
  for (std::uint32_t t = 0; t < s.triangle_count(); ++t) {
    in.triangle.push_back(t);
    in.area.push_back(s.area()[t]);
    in.hits.push_back(hits_each);
    in.may_join.push_back(1);
  }
  return in;
}

// Per cluster (by its first piece), its members.
std::map<std::uint32_t, std::vector<std::uint32_t>> members(const std::vector<std::uint32_t>& cluster) {
  std::map<std::uint32_t, std::vector<std::uint32_t>> m;
  for (std::uint32_t i = 0; i < cluster.size(); ++i) m[cluster[i]].push_back(i);
  return m;
}

}  // namespace

TEST(Cluster, PiecesWithEnoughHitsStayTheirOwn) {
  const sc::Scene s(floor_scene(1, 8, 0.5));
  const auto cluster = sv::cluster_pieces(s, input_of(s, 40), {});
  for (std::uint32_t i = 0; i < cluster.size(); ++i) EXPECT_EQ(cluster[i], i);
}

TEST(Cluster, FewHitsMergeIntoClustersOfAtLeastMinHits) {
  // 512 triangles of one hit each: halving stops where a half would hold fewer than 16,
  // so every cluster holds 16 to 31 (the halves of a uniform floor are even in area and hits).
  const sc::Scene s(floor_scene(1, 16, 0.5));
  const auto cluster = sv::cluster_pieces(s, input_of(s, 1), {});
  const auto m = members(cluster);
  EXPECT_GT(m.size(), 8u);
  for (const auto& [first, pieces] : m) {
    EXPECT_EQ(first, pieces.front());  // named by its first piece
    EXPECT_GE(pieces.size(), 16u);
    EXPECT_LT(pieces.size(), 32u);
  }
}

TEST(Cluster, AShadowsEdgeIsKeptWhereTheHitsDiffer) {
  // The floor's half x < 0 lit (one hit a triangle), x > 0 dark: the first halving sees
  // 256 against 0 (16 standard deviations) and keeps them apart; the dark half is one cluster.
  const sc::Scene s(floor_scene(1, 16, 0.5));
  sv::ClusterInput in = input_of(s, 1);
  auto centre_x = [&](std::uint32_t t) {
    const auto& tri = s.triangles()[t];
    return (s.vertices()[tri[0]].x + s.vertices()[tri[1]].x + s.vertices()[tri[2]].x) / 3;
  };
  for (std::uint32_t t = 0; t < s.triangle_count(); ++t)
    if (centre_x(t) > 0) in.hits[t] = 0;
  const auto cluster = sv::cluster_pieces(s, in, {});
  std::set<std::uint32_t> dark;
  for (const auto& [first, pieces] : members(cluster)) {
    bool lit = false, unlit = false;
    for (const std::uint32_t t : pieces) (centre_x(t) > 0 ? unlit : lit) = true;
    EXPECT_FALSE(lit && unlit) << "cluster " << first << " spans the edge";
    if (unlit) dark.insert(first);
  }
  EXPECT_EQ(dark.size(), 1u);
}

TEST(Cluster, NeverAcrossMaterialsCreasesSidednessOrPiecesThatMayNotJoin) {
  // The closed room's six faces meet at 90 degrees: no cluster takes two. On the floor
  // scene, a second material on half of it and a piece that may not join stay apart.
  const sc::Scene room(closed_room(6, 0.5));
  const auto in_room = input_of(room, 0.1);
  for (const auto& [first, pieces] : members(sv::cluster_pieces(room, in_room, {})))
    for (const std::uint32_t t : pieces) EXPECT_GT(sc::dot(room.normal()[t], room.normal()[first]), 0.999);
  sc::SceneDescription d = floor_scene(1, 8, 0.5);
  d.materials.push_back(d.materials[0]);
  for (std::size_t t = 0; t < d.triangles.size() / 2; ++t) d.triangle_material[t] = 1;
  d.two_sided.assign(d.triangles.size(), 0);
  d.two_sided[d.triangles.size() - 1] = 1;
  const sc::Scene s(std::move(d));
  sv::ClusterInput in = input_of(s, 0.1);
  in.may_join[70] = 0;
  const auto cluster = sv::cluster_pieces(s, in, {});
  EXPECT_EQ(cluster[70], 70u);
  EXPECT_EQ(cluster[s.triangle_count() - 1], s.triangle_count() - 1);
  for (const auto& [first, pieces] : members(cluster))
    for (const std::uint32_t t : pieces) EXPECT_EQ(s.triangle_material()[t], s.triangle_material()[first]);
}

TEST(Cluster, InTheFurnaceClustersFillTheHolesAndLowerTheError) {
  // The analytic furnace (rho = 1/2, L0 = 1/2) in a closed room of 6 x 32 x 32 x 2 = 12288
  // triangles with 4096 truncated paths of 7 segments: about 2.3 hits a triangle, so per
  // triangle e^-2.3, 10 %, receive nothing. With clusters of 16 none is left black, the power on every
  // surface is the same (the tallies are only regrouped), and the error against the
  // exact L (the truncated series) falls by more than 2 (a cluster of n hits: 1/sqrt(n)).
  sc::SceneDescription d = closed_room(32, 0.5);
  sc::make_analytic(d, {0.5, 0.5, 0.5}, {0.5, 0.5, 0.5});
  const sc::Scene room(std::move(d));
  const std::uint32_t bounces = 6;
  sv::Solution alone = qmcrad::test::solve(room, qmc::SequenceKind::Sobol, 4096, bounces);
  sv::Solution clustered = alone;
  clustered.settings.cluster_hits = 16;
  clustered.compute_radiance(room);
  EXPECT_GT(alone.unhit_triangles(room), room.triangle_count() / 20);
  EXPECT_EQ(clustered.unhit_triangles(room), 0u);
  const double exact = qmcrad::test::truncated_series(0.5, 0.5, bounces) - 0.5;  // L_A
  double power_alone = 0, power_clustered = 0, e_alone = 0, e_clustered = 0, area = 0;
  for (std::size_t t = 0; t < room.triangle_count(); ++t) {
    const double a = room.area()[t];
    power_alone += a * alone.reflected[t].r;
    power_clustered += a * clustered.reflected[t].r;
    e_alone += a * std::pow(alone.reflected[t].r - exact, 2);
    e_clustered += a * std::pow(clustered.reflected[t].r - exact, 2);
    area += a;
  }
  // Sums of the same tallies in another grouping: equal but for the doubles' rounding.
  EXPECT_NEAR(power_clustered / power_alone, 1, 1e-12);
  EXPECT_LT(std::sqrt(e_clustered / area), 0.5 * std::sqrt(e_alone / area));
}

TEST(Cluster, TheSettingTravelsInTheSolutionFile) {
  const sc::Scene s = qmcrad::test::data_scene("cube");
  sv::Solution sol = qmcrad::test::solve(s, qmc::SequenceKind::Sobol, 32, 4);
  sol.settings.cluster_hits = 24;
  sol.compute_radiance(s);
  const std::string path = ::testing::TempDir() + "cluster.sol";
  sv::write_solution(sol, path);
  const sv::Solution back = sv::read_solution(path);
  EXPECT_EQ(back.settings.cluster_hits, 24);
  EXPECT_EQ(back.reflected, sol.reflected);
  EXPECT_EQ(back.cluster, sol.cluster);
  ASSERT_EQ(back.cluster.size(), s.triangle_count());
  // 32 paths of 5 segments on the 12 triangles: each face's two share (fewer than 24 hits).
  EXPECT_EQ(sv::count_clusters(back.cluster).clusters, 6u);
  // The file's irradiance is the cluster's: equal on every member.
  const std::vector<sc::Color> e = sv::irradiance(back);
  for (std::uint32_t t = 0; t < e.size(); ++t) EXPECT_EQ(e[t], e[back.cluster[t]]);
  // A table that names a later piece, or a piece that is not its own cluster, is refused.
  sv::Solution bad = sol;
  bad.cluster[3] = 5;
  sv::write_solution(bad, path);
  EXPECT_THROW(
      {
        try {
          sv::read_solution(path);
        } catch (const sv::SolutionError& err) {
          EXPECT_NE(std::string(err.what()).find("piece 3's cluster 5 is not a cluster's first piece"), std::string::npos)
              << err.what();
          throw;
        }
      },
      sv::SolutionError);
}
