#include "qmcrad/scene/ray_caster.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "qmcrad/scene/import.hpp"

namespace sc = qmcrad::scene;

namespace {

sc::Scene cube(double scale = 1, sc::Vec3 offset = {}) {
  sc::Scene s = sc::load_scene(std::string(QMCRAD_FIXTURES) + "cube.obj").scene;
  for (auto& v : s.vertices) v = offset + scale * v;
  s.finalize();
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
  EXPECT_NEAR(h.t, 0.5, 1e-6);  // Embree's float t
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
  std::vector<sc::Hit> hits(rays.size());
  std::vector<std::uint8_t> blocked(rays.size());
  caster.intersect(rays, hits);
  caster.occluded(rays, blocked);
  for (std::size_t k = 0; k < rays.size(); ++k) {
    const sc::Hit h = caster.intersect(rays[k]);
    EXPECT_EQ(hits[k].triangle, h.triangle);
    EXPECT_EQ(hits[k].t, h.t);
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
      const sc::Vec3 d = cosine_direction(s.normal[t], u(rng), u(rng));
      const sc::Hit h = caster.intersect(caster.spawn(p, s.normal[t], d));
      if (!h.hit()) {
        ++leaks;
        continue;
      }
      if (sc::dot(s.normal[h.triangle], s.normal[t]) > 0.999) ++self;  // the same wall
    }
    EXPECT_EQ(leaks, 0) << "scale " << c.scale << " offset " << c.offset.x;
    EXPECT_EQ(self, 0) << "scale " << c.scale << " offset " << c.offset.x;
  }
}
