#include "qmcrad/scene/ray_caster.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "qmcrad/scene/import.hpp"

namespace sc = qmcrad::scene;

namespace {

sc::Scene cube(double scale = 1, sc::Vec3 offset = {}) {
  sc::SceneDescription s_d = sc::load_scene(std::string(QMCRAD_FIXTURES) + "cube.obj").scene.description();
  for (auto& v : s_d.vertices) v = offset + scale * v;
  sc::Scene s(std::move(s_d));
  return s;
}

// A cosine-distributed direction about unit normal n.
sc::Vec3 cosine_direction(sc::Vec3 n, double u1, double u2) {
  const sc::Vec3 a = std::abs(n.x) > 0.5 ? sc::Vec3{0, 1, 0} : sc::Vec3{1, 0, 0};
  const sc::Vec3 t = (1.0 / sc::length(sc::cross(a, n))) * sc::cross(a, n);
  const sc::Vec3 b = sc::cross(n, t);
  const double r = std::sqrt(u1), phi = 2 * M_PI * u2;
  return (r * std::cos(phi)) * t + (r * std::sin(phi)) * b + std::sqrt(std::max(0.0, 1 - u1)) * n;
}

}  // namespace

TEST(RayCaster, ClosestHitFromInside) {
  const sc::Scene s = cube();
  const sc::RayCaster caster(s);
  const sc::Hit h = caster.intersect({{0.5, 0.5, 0.5}, {1, 0, 0}});
  ASSERT_TRUE(h.hit());
  EXPECT_NEAR(h.t, 0.5, 1e-6);       // Embree's float t
  EXPECT_DOUBLE_EQ(h.point.x, 1.0);  // projected onto the wall's plane in double
  EXPECT_NEAR(h.point.y, 0.5, 1e-6);
  EXPECT_EQ(h.normal, (sc::Vec3{-1, 0, 0}));
  EXPECT_FALSE(h.back_face);
  EXPECT_EQ(s.material_of(h.triangle).name, "red");
  // From outside the walls are seen from behind.
  const sc::Hit back = caster.intersect({{2, 0.5, 0.5}, {-1, 0, 0}});
  ASSERT_TRUE(back.hit());
  EXPECT_TRUE(back.back_face);
  EXPECT_NEAR(back.t, 1.0, 1e-6);
  EXPECT_FALSE(caster.intersect({{2, 0.5, 0.5}, {1, 0, 0}}).hit());
  // tmax limits the search.
  EXPECT_FALSE(caster.intersect({{0.5, 0.5, 0.5}, {1, 0, 0}, 0, 0.4}).hit());
}

TEST(RayCaster, Occlusion) {
  const sc::Scene s = cube();
  const sc::RayCaster caster(s);
  EXPECT_FALSE(caster.occluded({{0.2, 0.2, 0.2}, {0.6, 0.6, 0.6}, 0, 1}));
  EXPECT_TRUE(caster.occluded({{0.5, 0.5, 0.5}, {1, 0, 0}, 0, 10}));
  // A shadow ray from a floor point to a ceiling point is free; past the ceiling it is not.
  const sc::Ray r = caster.spawn_to({0.5, 0.5, 0}, {0, 0, 1}, {0.3, 0.3, 1});
  EXPECT_FALSE(caster.occluded(r));
}

TEST(RayCaster, BatchesEqualSingleRays) {
  const sc::Scene s = cube();
  const sc::RayCaster caster(s);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<sc::Ray> rays;
  for (int k = 0; k < 200; ++k) rays.push_back({{u(rng), u(rng), u(rng)}, {u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5}});
  // Rays through the cube's edges and corners, where the edge rule looks past a back face
  // (a second cast inside the batch).
  for (int k = 0; k < 100; ++k) {
    const sc::Vec3 o{u(rng), u(rng), u(rng)};
    const sc::Vec3 edge{1, 1, u(rng)}, corner{0, 1, 1};
    rays.push_back({o, (k % 2 ? edge : corner) - o});
  }
  std::vector<sc::Hit> hits(rays.size());
  std::vector<std::uint8_t> blocked(rays.size());
  caster.intersect(rays, hits);
  caster.occluded(rays, blocked);
  for (std::size_t k = 0; k < rays.size(); ++k) {
    const sc::Hit h = caster.intersect(rays[k]);
    EXPECT_EQ(hits[k].triangle, h.triangle);
    EXPECT_EQ(hits[k].t, h.t);
    EXPECT_EQ(hits[k].point, h.point);
    EXPECT_EQ(hits[k].u, h.u);
    EXPECT_EQ(hits[k].v, h.v);
    EXPECT_EQ(hits[k].back_face, h.back_face);
    EXPECT_EQ(blocked[k], h.hit() ? 1 : 0);
  }
}

TEST(RayCaster, InvalidRaysThrowInsteadOfAborting) {
  const sc::Scene s = cube();
  const sc::RayCaster caster(s);
  const double nan = std::nan(""), inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(caster.intersect({{nan, 0, 0}, {1, 0, 0}}), sc::SceneError);
  EXPECT_THROW(caster.intersect({{0, 0, 0}, {inf, 0, 0}}), sc::SceneError);
  EXPECT_THROW(caster.intersect({{0, 0, 0}, {0, 0, 0}}), sc::SceneError);
  EXPECT_THROW(caster.occluded({{0, 0, 0}, {1, 0, 0}, 2, 1}), sc::SceneError);
  EXPECT_THROW(caster.occluded({{0, 0, 0}, {1, 0, 0}, -1, 1}), sc::SceneError);
  // The one-sum finiteness test: an infinity and its negative (a NaN sum), a NaN alone.
  EXPECT_THROW(caster.intersect({{inf, -inf, 0}, {1, 0, 0}}), sc::SceneError);
  EXPECT_THROW(caster.intersect({{0.5, 0.5, 0.5}, {1, nan, 0}}), sc::SceneError);
}

TEST(RayCaster, APinnedInstructionSetCastsTheSameScene) {
  // The CPU's best kernels and SSE4.2's, pinned: hits on the same
  // triangles at distances within float rounding (the kernels may differ in the last
  // bits, which is why the golden test pins one); an unknown name is refused.
  const sc::Scene s = cube();
  const sc::RayCaster best(s), sse(s, {.isa = "sse4.2"});
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.1, 0.9);
  for (int k = 0; k < 500; ++k) {
    const sc::Ray r{{u(rng), u(rng), u(rng)}, {u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5}};
    const sc::Hit a = best.intersect(r), b = sse.intersect(r);
    ASSERT_EQ(a.triangle, b.triangle);
    EXPECT_NEAR(a.t, b.t, 1e-5 * a.t);  // a few float ulps of the distance
  }
  EXPECT_THROW(sc::RayCaster(s, {.isa = "mmx"}), sc::SceneError);
}

TEST(RayCaster, ClosedCubeNeitherLeaksNorSelfIntersectsAtAnyScaleOrPlace) {
  // Rays leave random points of every wall, cosine-distributed. In a closed scene each must
  // hit a wall (no leak through the shared edges) and never its own wall's plane (no
  // self-intersection). The same at 1 mm, 1 m, 10 km, and 10^5 m from the origin.
  struct Case {
    double scale;
    sc::Vec3 offset;
  };
  for (const Case c : {Case{1, {}}, Case{1e-3, {}}, Case{1e4, {}}, Case{1, {1e5, -1e5, 1e5}}}) {
    const sc::Scene s = cube(c.scale, c.offset);
    const sc::RayCaster caster(s);
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(0, 1);
    int leaks = 0, self = 0;
    for (int k = 0; k < 20000; ++k) {
      const std::size_t t = static_cast<std::size_t>(k) % s.triangle_count();
      double a = u(rng), b = u(rng);
      if (a + b > 1) {
        a = 1 - a;
        b = 1 - b;
      }
      const sc::Vec3 p = s.vertex(t, 0) + a * (s.vertex(t, 1) - s.vertex(t, 0)) + b * (s.vertex(t, 2) - s.vertex(t, 0));
      const sc::Vec3 d = cosine_direction(s.normal()[t], u(rng), u(rng));
      const sc::Hit h = caster.intersect(caster.spawn(p, s.normal()[t], d));
      if (!h.hit()) {
        ++leaks;
        continue;
      }
      if (sc::dot(s.normal()[h.triangle], s.normal()[t]) > 0.999) ++self;  // the same wall
    }
    EXPECT_EQ(leaks, 0) << "scale " << c.scale << " offset " << c.offset.x;
    EXPECT_EQ(self, 0) << "scale " << c.scale << " offset " << c.offset.x;
  }
}

namespace {

// The double-precision reference: the closest hit of a ray over every triangle
// (Moller-Trumbore in double), and the hit's distance to the triangle's nearest edge in
// barycentric terms (the smallest barycentric coordinate).
struct ReferenceHit {
  std::uint32_t triangle = sc::kNoHit;
  double t = std::numeric_limits<double>::infinity();
  double edge = 0;
};

ReferenceHit reference_hit(const sc::Scene& s, const sc::Ray& r) {
  ReferenceHit best;
  for (std::uint32_t k = 0; k < s.triangle_count(); ++k) {
    const sc::Vec3 a = s.vertex(k, 0), e1 = s.vertex(k, 1) - a, e2 = s.vertex(k, 2) - a;
    const sc::Vec3 p = sc::cross(r.direction, e2);
    const double det = sc::dot(e1, p);
    if (std::abs(det) < 1e-300) continue;
    const sc::Vec3 o = r.origin - a;
    const double u = sc::dot(o, p) / det;
    const sc::Vec3 q = sc::cross(o, e1);
    const double v = sc::dot(r.direction, q) / det;
    const double t = sc::dot(e2, q) / det;
    if (u < 0 || v < 0 || u + v > 1 || !(t > r.tmin) || t >= best.t) continue;
    best = {k, t, std::min({u, v, 1 - u - v})};
  }
  return best;
}

}  // namespace

TEST(RayCaster, FloatBvhAgainstADoublePrecisionReference) {
  // Embree intersects in single precision (coordinates relative to the scene's centre);
  // qmcrad recomputes the hit point in double on the triangle's plane. Against a
  // brute-force double-precision intersection, over 20,000 rays from the Cornell box's
  // surfaces, and the same rays 10^5 m from the origin: the triangle differs only where
  // the reference hit is within 1e-5 (barycentric) of an edge, where either answer is
  // right to float precision. The hit point's error times the cosine of incidence stays
  // near float's rounding of the centred coordinates; at grazing incidence the point
  // slides along the ray by that over the cosine.
  for (const double shift : {0.0, 1e5}) {
    sc::SceneDescription s_d = sc::load_scene(std::string(QMCRAD_DATA) + "scenes/cornell-box/scene.toml").scene.description();
    for (auto& v : s_d.vertices) v = v + sc::Vec3{shift, shift, -shift};
    sc::Scene s(std::move(s_d));
    const sc::RayCaster caster(s);
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u01(0, 1);
    std::size_t different = 0;
    double worst_t = 0, worst_point = 0, worst_scaled = 0;
    const double diag = s.bounds().diagonal();
    for (int i = 0; i < 20000; ++i) {
      const auto k = static_cast<std::uint32_t>(rng() % s.triangle_count());
      double a = u01(rng), b = u01(rng);
      if (a + b > 1) a = 1 - a, b = 1 - b;
      const sc::Vec3 p = s.vertex(k, 0) + a * (s.vertex(k, 1) - s.vertex(k, 0)) + b * (s.vertex(k, 2) - s.vertex(k, 0));
      const sc::Ray r = caster.spawn(p, s.normal()[k], cosine_direction(s.normal()[k], u01(rng), u01(rng)));
      const sc::Hit h = caster.intersect(r);
      const ReferenceHit ref = reference_hit(s, r);
      ASSERT_EQ(h.hit(), ref.triangle != sc::kNoHit);
      if (!h.hit()) continue;
      if (h.triangle != ref.triangle) {
        ++different;
        EXPECT_LT(ref.edge, 1e-5) << "ray " << i << ": triangle " << h.triangle << " against " << ref.triangle;
        continue;
      }
      worst_t = std::max(worst_t, std::abs(h.t * sc::length(r.direction) - ref.t * sc::length(r.direction)) / diag);
      const double point_error = sc::length(h.point - (r.origin + ref.t * r.direction)) / diag;
      const double cosine = std::abs(sc::dot(h.normal, r.direction)) / sc::length(r.direction);
      worst_point = std::max(worst_point, point_error);
      worst_scaled = std::max(worst_scaled, point_error * cosine);
    }
    EXPECT_LT(worst_t, 2.5e-6) << "shift " << shift;
    EXPECT_LE(different, 20u) << "shift " << shift;
    // Measured, at both places: 0 different triangles; t and point errors up to 7.6e-7 of
    // the diagonal, on grazing rays: the float error of the distance to the plane, about
    // 1e-7 of the diagonal (2 float ulps of the centred coordinates), grows as 1/cos of
    // the incidence along the ray. Bounds: 3x those.
    EXPECT_LT(worst_point, 2.5e-6) << "shift " << shift;
    EXPECT_LT(worst_scaled, 3e-7) << "shift " << shift;
  }
}

TEST(RayCaster, ARayThroughABoxEdgeHitsTheFaceItSees) {
  // A box seen from outside (the fixture cube with its faces turned outward). Rays that
  // pass exactly through its bottom-back edge (y = 0, z = 0), coming from below and in
  // front: the bottom face (normal -y) faces them, the back face (normal -z) turns its back,
  // and both are reached at the same distance. The hit must be the face the ray sees, not
  // the back of the other (which would absorb a particle: docs/NUMERICS.md).
  sc::SceneDescription s_d = sc::load_scene(std::string(QMCRAD_FIXTURES) + "cube.obj").scene.description();
  for (auto& t : s_d.triangles) std::swap(t[1], t[2]);
  sc::Scene s(std::move(s_d));
  const sc::RayCaster caster(s);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u01(0, 1);
  // Without the look-past, 3882 of these 20000 rays returned the back face; the others hit
  // the bottom face at the edge, or graze past it (a miss): both right to float precision.
  int back = 0, hits = 0;
  for (int i = 0; i < 20000; ++i) {
    const double x = 0.02 + 0.96 * u01(rng), a = 0.2 + 1.2 * u01(rng);  // along the edge; the slope
    const sc::Vec3 edge{x, 0, 0}, d{0.3 * (u01(rng) - 0.5), 1, -a};
    const sc::Hit h = caster.intersect({edge - 1.0 * d, d});
    if (!h.hit()) continue;
    ++hits;
    if (h.back_face) ++back;
    EXPECT_LT(std::abs(h.t - 1), 1e-5) << i;
    EXPECT_LT(std::abs(h.point.y), 1e-6) << i;  // on the bottom face, at the edge
  }
  EXPECT_EQ(back, 0) << "of " << hits;
  EXPECT_GT(hits, 10000);
  // A box with its faces turned inward (flipped, seen from outside) is still hit from
  // behind away from its edges, and said so.
  const sc::Scene inward = sc::load_scene(std::string(QMCRAD_FIXTURES) + "cube.obj").scene;
  const sc::RayCaster inward_caster(inward);
  const sc::Hit flipped = inward_caster.intersect({{0.5, 0.4, -1}, {0, 0, 1}});
  ASSERT_TRUE(flipped.hit());
  EXPECT_TRUE(flipped.back_face);
}

// A sheet drawn as two one-sided faces back to back (a wall's two finishes, as assimp's
// regr01.obj draws its walls): both lie at the same distance from every ray, and Embree
// returns either. Each side must be hit on its own face, whichever comes first in the
// file, singly and in batches; without the rule about half the rays hit the back.
TEST(RayCaster, ASheetOfTwoFacesBackToBackIsHitOnTheSideTheRaySees) {
  for (const bool up_first : {true, false}) {
    sc::SceneDescription d;
    d.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    const std::vector<std::array<std::uint32_t, 3>> up{{0, 1, 2}, {0, 2, 3}}, down{{0, 2, 1}, {0, 3, 2}};
    for (const auto* half : up_first ? std::array{&up, &down} : std::array{&down, &up})
      d.triangles.insert(d.triangles.end(), half->begin(), half->end());
    d.materials.push_back({});
    d.triangle_material.assign(4, 0);
    const sc::Scene s(std::move(d));
    const sc::RayCaster caster(s);
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u01(0, 1);
    std::vector<sc::Ray> rays;
    for (int i = 0; i < 2000; ++i) {
      const double side = i % 2 ? 1 : -1;  // from above, then from below
      const sc::Vec3 at{0.05 + 0.9 * u01(rng), 0.05 + 0.9 * u01(rng), 0};
      const sc::Vec3 dir{0.4 * (u01(rng) - 0.5), 0.4 * (u01(rng) - 0.5), -side};
      rays.push_back({at - 1.0 * dir, dir});
    }
    std::vector<sc::Hit> batch(rays.size());
    caster.intersect(rays, batch);
    for (std::size_t i = 0; i < rays.size(); ++i) {
      const sc::Hit h = caster.intersect(rays[i]);
      ASSERT_TRUE(h.hit()) << i;
      EXPECT_FALSE(h.back_face) << i << (up_first ? " up first" : " down first");
      EXPECT_DOUBLE_EQ(h.normal.z, -rays[i].direction.z / std::abs(rays[i].direction.z)) << i;
      EXPECT_EQ(batch[i].triangle, h.triangle) << i;
    }
  }
}

// A hit's barycentric weights (u, v) of vertices 1 and 2 give back its point: the element
// of the solution that holds a hit is found from them.
TEST(RayCaster, HitsCarryTheirBarycentricCoordinates) {
  const sc::Scene s = cube();
  const sc::RayCaster caster(s);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u01(0, 1);
  for (int k = 0; k < 2000; ++k) {
    const sc::Hit h = caster.intersect({{0.5, 0.5, 0.5}, cosine_direction({0, 0, 1}, u01(rng), u01(rng))});
    ASSERT_TRUE(h.hit());
    ASSERT_GE(h.u, 0.0);
    ASSERT_GE(h.v, 0.0);
    ASSERT_LE(h.u + h.v, 1.0);
    const sc::Vec3 a = s.vertex(h.triangle, 0);
    const sc::Vec3 p = a + h.u * (s.vertex(h.triangle, 1) - a) + h.v * (s.vertex(h.triangle, 2) - a);
    // 1e-12 m: the point is this one put back on the plane in double (the cube's walls lie
    // in coordinate planes, so the projection moves it by rounding only).
    EXPECT_LT(sc::length(p - h.point), 1e-12) << k;
  }
}
