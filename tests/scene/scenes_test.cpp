// The scenes of data/scenes/: they load, have lights and a camera, and the closed ones
// are closed (the analytic furnace tests need that).

#include <gtest/gtest.h>

#include "qmcrad/scene/import.hpp"
#include "qmcrad/scene/ray_caster.hpp"
#include "qmcrad/scene/validate.hpp"

namespace sc = qmcrad::scene;

namespace {

struct Expect {
  const char* name;
  std::size_t min_triangles, max_triangles;
  bool closed;
};

}  // namespace

TEST(Scenes, LoadValidateAndCast) {
  for (const Expect e :
       {Expect{"cube", 12, 12, true}, Expect{"cornell-box", 46, 46, false}, Expect{"cornell-box-8x8", 900, 1100, false},
        Expect{"cornell-box-mirror", 900, 1100, false}, Expect{"office", 240, 320, true}, Expect{"living-room", 3300, 3900, true},
        Expect{"teapot-box", 1400, 1600, true}}) {
    const auto loaded = sc::load_scene(std::string(QMCRAD_DATA) + "scenes/" + e.name + "/scene.toml");
    const sc::Scene& s = loaded.scene;
    EXPECT_TRUE(loaded.warnings.empty()) << e.name;
    EXPECT_GE(s.triangle_count(), e.min_triangles) << e.name;
    EXPECT_LE(s.triangle_count(), e.max_triangles) << e.name;
    EXPECT_FALSE(s.lights().empty()) << e.name;
    ASSERT_EQ(s.cameras().size(), 1u) << e.name;
    const auto r = sc::validate(s);
    EXPECT_EQ(r.closed, e.closed) << e.name;
    EXPECT_FALSE(r.unusable) << e.name;
    EXPECT_EQ(r.degenerate_faces, 0u) << e.name;
    EXPECT_EQ(r.duplicate_vertices, 0u) << e.name;
    EXPECT_EQ(r.inconsistent_edges, 0u) << e.name;
    // The camera sees the scene: its central ray hits a front face.
    const sc::RayCaster caster(s);
    const sc::Camera& c = s.cameras()[0];
    const sc::Hit h = caster.intersect({c.eye, c.look_at - c.eye});
    ASSERT_TRUE(h.hit()) << e.name;
    EXPECT_FALSE(h.back_face) << e.name;
  }
}

TEST(Scenes, CornellBoxMirrorHasAMirror) {
  const auto s = sc::load_scene(std::string(QMCRAD_DATA) + "scenes/cornell-box-mirror/scene.toml").scene;
  std::size_t mirrors = 0;
  for (std::size_t t = 0; t < s.triangle_count(); ++t) mirrors += s.material_of(t).is_mirror() ? 1u : 0u;
  EXPECT_EQ(mirrors, 160u);  // the tall block: 5 faces of 4 x 4 cells, 2 triangles each
  // Its fingerprint as before materials had kinds (a mirror flag then): solution files
  // written then still match.
  EXPECT_EQ(s.fingerprint(), 0x3e3b69dcfb6c3c17u);
}
