// The scene model (scene.cpp): its fingerprint, and the camera framed when a file names none.

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "qmcrad/scene/import.hpp"
#include "qmcrad/scene/photometry.hpp"

#include "helpers.hpp"

namespace sc = qmcrad::scene;
using Kind = sc::SceneError::Kind;

using namespace qmcrad::scene::testing;

TEST(Scene, FingerprintIsStableAndSensitive) {
  const auto a = sc::load_scene(fixture("cube.obj")).scene;
  const auto b = sc::load_scene(fixture("cube.obj")).scene;
  EXPECT_EQ(a.fingerprint(), b.fingerprint());
  // The scene made again of its description, edited.
  auto edited = [&](const auto& edit) {
    sc::SceneDescription d = a.description();
    edit(d);
    return sc::Scene(std::move(d));
  };
  EXPECT_EQ(edited([](sc::SceneDescription&) {}).fingerprint(), a.fingerprint());
  EXPECT_NE(edited([](sc::SceneDescription& d) { d.vertices[3].x += 1e-12; }).fingerprint(), a.fingerprint());
  EXPECT_NE(edited([](sc::SceneDescription& d) { d.materials[0].reflectance.r = 0.71; }).fingerprint(), a.fingerprint());
  // Names do not change a solution, nor do cameras.
  EXPECT_EQ(edited([](sc::SceneDescription& d) { d.materials[0].name = "other"; }).fingerprint(), a.fingerprint());
  EXPECT_EQ(edited([](sc::SceneDescription& d) { d.cameras[0].fov_y = 10; }).fingerprint(), a.fingerprint());
}

namespace {

// An axis-aligned box [0, 2] x [0, 1] x [0, 3] of 12 triangles, normals in (a room) or out,
// leaving out the faces named in skip ("-x", "+x", "-y", "+y", "-z", "+z").
sc::Scene box(bool inward, const std::set<std::string>& skip = {}) {
  sc::SceneDescription s_d;
  s_d.materials = {{"wall", sc::MaterialKind::Diffuse, {0.5, 0.5, 0.5}, {}}};
  auto quad = [&](sc::Vec3 a, sc::Vec3 b, sc::Vec3 c, sc::Vec3 d) {  // counter-clockwise seen from outside
    const auto n = static_cast<std::uint32_t>(s_d.vertices.size());
    for (const sc::Vec3& v : {a, b, c, d}) s_d.vertices.push_back(v);
    if (inward) {
      s_d.triangles.push_back({n, n + 2, n + 1});
      s_d.triangles.push_back({n, n + 3, n + 2});
    } else {
      s_d.triangles.push_back({n, n + 1, n + 2});
      s_d.triangles.push_back({n, n + 2, n + 3});
    }
  };
  const double X = 2, Y = 1, Z = 3;
  if (!skip.count("-z")) quad({0, 0, 0}, {0, Y, 0}, {X, Y, 0}, {X, 0, 0});
  if (!skip.count("+z")) quad({0, 0, Z}, {X, 0, Z}, {X, Y, Z}, {0, Y, Z});
  if (!skip.count("-x")) quad({0, 0, 0}, {0, 0, Z}, {0, Y, Z}, {0, Y, 0});
  if (!skip.count("+x")) quad({X, 0, 0}, {X, Y, 0}, {X, Y, Z}, {X, 0, Z});
  if (!skip.count("-y")) quad({0, 0, 0}, {X, 0, 0}, {X, 0, Z}, {0, 0, Z});
  if (!skip.count("+y")) quad({0, Y, 0}, {0, Y, Z}, {X, Y, Z}, {X, Y, 0});
  s_d.triangle_material.assign(s_d.triangles.size(), 0);
  sc::Scene s(std::move(s_d));
  return s;
}

bool inside(const sc::Camera& c, const sc::Scene& s) {
  return c.eye.x > s.bounds().lo.x && c.eye.x < s.bounds().hi.x && c.eye.y > s.bounds().lo.y && c.eye.y < s.bounds().hi.y &&
         c.eye.z > s.bounds().lo.z && c.eye.z < s.bounds().hi.z;
}

}  // namespace

TEST(Scene, AnAutomaticCameraGoesInsideOnlyAClosedRoom) {
  const sc::Scene room = box(true);
  EXPECT_TRUE(inside(sc::frame_camera(room), room));
  EXPECT_TRUE(inside(sc::frame_camera(room, sc::Framing::GltfFront), room));
  // A room without its +z wall, a box seen from outside, and a backdrop (two walls facing
  // the centre, the rest missing) are framed from outside: from -z, or from +z looking
  // down -z for glTF; the bounding sphere (radius 1.87) in 40 degrees: 5.47 from the centre.
  for (const sc::Scene& s : {box(true, {"+z"}), box(false), box(true, {"+z", "-x", "+x", "-y", "+y"})}) {
    const sc::Camera minus = sc::frame_camera(s), front = sc::frame_camera(s, sc::Framing::GltfFront);
    EXPECT_FALSE(inside(minus, s));
    EXPECT_LT(minus.eye.z, s.bounds().lo.z);
    EXPECT_GT(front.eye.z, s.bounds().hi.z);
    const double r = 0.5 * s.bounds().diagonal();
    EXPECT_NEAR(front.eye.z - s.bounds().centre().z, r / std::sin(20 * M_PI / 180), 1e-9);
    EXPECT_EQ(front.look_at, s.bounds().centre());
  }
}
