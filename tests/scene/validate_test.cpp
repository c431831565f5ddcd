#include "qmcrad/scene/validate.hpp"

#include <cstdio>
#include <filesystem>

#include <gtest/gtest.h>

#include "qmcrad/scene/export.hpp"
#include "qmcrad/scene/import.hpp"

namespace sc = qmcrad::scene;

namespace {

sc::Scene load(const std::string& name) { return sc::load_scene(std::string(QMCRAD_FIXTURES) + name).scene; }

sc::ValidationReport check(const std::string& name) { return sc::validate(load(name)); }

}  // namespace

TEST(Validate, ClosedLitCubeIsClean) {
  const auto r = check("lit_cube.obj");
  EXPECT_EQ(r.triangles, 12u);
  EXPECT_EQ(r.vertices, 8u);
  EXPECT_EQ(r.lights, 2u);
  EXPECT_EQ(r.materials, 2u);
  EXPECT_TRUE(r.closed);
  EXPECT_TRUE(r.self_intersections_checked);
  EXPECT_FALSE(r.has_warnings());
  EXPECT_FALSE(r.unusable);
  EXPECT_NEAR(r.weld_tolerance, 1e-6 * std::sqrt(3.0), 1e-18);
}

TEST(Validate, EachDefectIsCounted) {
  const auto open = check("open_box.obj");
  EXPECT_FALSE(open.closed);
  EXPECT_EQ(open.boundary_edges, 4u);
  const auto soup = check("soup_cube.obj");
  EXPECT_EQ(soup.duplicate_vertices, 16u);  // 24 corners, 8 distinct
  EXPECT_TRUE(soup.closed);                 // judged on welded vertices
  const auto flipped = check("flipped_face.obj");
  EXPECT_EQ(flipped.inconsistent_edges, 4u);  // the floor's outline
  EXPECT_TRUE(flipped.closed);
  const auto degenerate = check("degenerate.obj");
  EXPECT_EQ(degenerate.degenerate_faces, 2u);
  const auto duplicate = check("duplicate_face.obj");
  EXPECT_EQ(duplicate.duplicate_faces, 2u);
  EXPECT_TRUE(duplicate.closed);
  const auto back = check("back_to_back.obj");
  EXPECT_EQ(back.coincident_faces, 0u);
  EXPECT_EQ(back.back_to_back_faces, 4u);  // the wall's two triangles and their reversed copies
  EXPECT_FALSE(back.closed);               // the reversed copy makes its edges shared by 3 faces
  EXPECT_GT(back.non_manifold_edges, 0u);
  const auto nm = check("non_manifold.obj");
  EXPECT_EQ(nm.non_manifold_edges, 1u);
  EXPECT_EQ(nm.boundary_edges, 2u);
  const auto cross = check("self_intersecting.obj");
  EXPECT_GE(cross.self_crossings, 2u);  // it pierces floor and ceiling
  EXPECT_EQ(cross.self_intersections, cross.self_crossings + cross.self_touchings);
  // A column standing on a floor touches it and crosses nothing: harmless, no warning.
  const auto column = check("touching.obj");
  EXPECT_EQ(column.self_crossings, 0u);
  EXPECT_GE(column.self_touchings, 4u);  // each wall's lower edge on a floor triangle
  EXPECT_EQ(column.self_intersections, column.self_touchings);
  EXPECT_EQ(column.boundary_edges, 4u);  // its open foot
  EXPECT_EQ(column.coincident_faces, 0u);
  const auto tiny = check("tiny.obj");
  EXPECT_EQ(tiny.tiny_triangles, 1u);
  EXPECT_EQ(tiny.degenerate_faces, 0u);
  for (const auto* r : {&open, &soup, &flipped, &degenerate, &duplicate, &back, &nm, &cross, &tiny})
    EXPECT_TRUE(r->has_warnings());
}

// Faces that each straddle the other's plane but meet at a point only (a corner of one on
// an edge of the other, as assimp's regr01.obj has its site against the base) touch: the
// segment where their planes meet leaves one face where it enters the other. Turned a
// little further, the same pair crosses.
TEST(Validate, ACornerOnAnEdgeTouchesAndDoesNotCross) {
  auto pair = [](double y) {
    sc::SceneDescription d;
    // A upright in x = 0 over y >= 0; B flat in z = 0, its corner (0, y, 0) on A's edge
    // (y = 0) or inside A (y > 0).
    d.vertices = {{0, 0, -1}, {0, 10, -1}, {0, 0, 1}, {5, -5, 0}, {-5, -5, 0}, {0, y, 0}};
    d.triangles = {{0, 1, 2}, {3, 4, 5}};
    d.materials.push_back({});
    d.triangle_material = {0, 0};
    return sc::validate(sc::Scene(std::move(d)));
  };
  const auto touch = pair(0);
  EXPECT_EQ(touch.self_intersections, 1u);
  EXPECT_EQ(touch.self_touchings, 1u);
  EXPECT_EQ(touch.self_crossings, 0u);
  const auto cross = pair(0.5);
  EXPECT_EQ(cross.self_crossings, 1u);
}

// A clean, closed box without an emitter is a valid mesh (a scene file may light it by
// material): usable, and its only warning is the missing light.
TEST(Validate, NoLightIsAWarningNotUnusable) {
  const auto r = check("no_light.obj");
  EXPECT_FALSE(r.unusable);
  EXPECT_TRUE(r.closed);
  EXPECT_EQ(r.lights, 0u);
  EXPECT_TRUE(r.has_warnings());
  EXPECT_EQ(r.boundary_edges + r.degenerate_faces + r.duplicate_vertices + r.duplicate_faces + r.inconsistent_edges, 0u);
}

TEST(Clean, WeldsDropsOrientsAndKeepsMaterials) {
  for (const char* name : {"soup_cube.obj", "flipped_face.obj", "degenerate.obj", "duplicate_face.obj"}) {
    const sc::Scene in = load(name);
    const sc::CleanResult c = sc::clean(in);
    const auto r = sc::validate(c.scene);
    EXPECT_TRUE(r.closed) << name;
    EXPECT_FALSE(r.has_warnings()) << name;
    EXPECT_EQ(r.triangles, 12u) << name;
    EXPECT_EQ(r.vertices, 8u) << name;
    EXPECT_NEAR(c.scene.total_area(), 6.0, 1e-12) << name;
    // The ceiling is still the light, and still faces inward (down).
    EXPECT_EQ(c.scene.lights().size(), 2u) << name;
    for (std::uint32_t t : c.scene.lights()) EXPECT_DOUBLE_EQ(c.scene.normal()[t].z, -1.0) << name;
    // Every face faces inward: the normal points to the centre.
    for (std::size_t t = 0; t < c.scene.triangle_count(); ++t) {
      const sc::Vec3 centroid = (1.0 / 3) * (c.scene.vertex(t, 0) + c.scene.vertex(t, 1) + c.scene.vertex(t, 2));
      EXPECT_GT(sc::dot(c.scene.normal()[t], sc::Vec3{0.5, 0.5, 0.5} - centroid), 0) << name << " face " << t;
    }
  }
  const auto soup = sc::clean(load("soup_cube.obj"));
  EXPECT_EQ(soup.counts.welded_vertices, 16u);
  const auto flipped = sc::clean(load("flipped_face.obj"));
  EXPECT_EQ(flipped.counts.flipped_faces, 2u);  // the floor's two triangles, not the other ten
  const auto degenerate = sc::clean(load("degenerate.obj"));
  EXPECT_EQ(degenerate.counts.dropped_degenerate, 2u);
  const auto duplicate = sc::clean(load("duplicate_face.obj"));
  EXPECT_EQ(duplicate.counts.dropped_duplicates, 2u);
}

// Clean-up changes the geometry alone: a scene file's lights, cameras, grids and site
// come through (a .glb of the result then holds them).
TEST(Clean, KeepsLightsCamerasAndGrids) {
  const sc::Scene in = load("lights/room_grid.toml");
  ASSERT_FALSE(in.light_sources().empty());
  const sc::CleanResult c = sc::clean(in);
  EXPECT_EQ(c.scene.light_sources(), in.light_sources());
  EXPECT_EQ(c.scene.cameras().size(), in.cameras().size());
  EXPECT_EQ(c.scene.grids().size(), in.grids().size());
  EXPECT_EQ(c.scene.site().has_value(), in.site().has_value());
  const std::string glb = (std::filesystem::temp_directory_path() / "qmcrad_clean_lights.glb").string();
  sc::write_mesh(c.scene, glb);
  EXPECT_EQ(sc::load_scene(glb).scene.light_sources().size(), in.light_sources().size());
  std::remove(glb.c_str());
}

// Coincident faces (coincident.obj): a face within another of its material, facing the
// same way, is dropped; a decal of another material is left, and counted; a face back to
// back with the floor is a sheet's other side, and left.
TEST(Clean, DropsACoincidentCopyAndLeavesWhatNeedsSplitting) {
  const sc::Scene in = load("coincident.obj");
  EXPECT_EQ(sc::validate(in).coincident_faces, 4u);    // a floor triangle and its copy; the other and the decal
  EXPECT_EQ(sc::validate(in).back_to_back_faces, 2u);  // the sheet and the floor triangle under it
  const sc::CleanResult c = sc::clean(in);
  EXPECT_EQ(c.counts.dropped_coincident, 1u);
  EXPECT_EQ(c.counts.coincident_left, 1u);  // the decal
  EXPECT_EQ(c.scene.triangle_count(), in.triangle_count() - 1);
  EXPECT_EQ(sc::validate(c.scene).coincident_faces, 2u);  // the floor triangle and the decal
  EXPECT_EQ(sc::validate(c.scene).back_to_back_faces, 2u);
  EXPECT_NEAR(c.scene.total_area(), in.total_area() - 0.5 * 0.7 * 0.7, 1e-12);  // the copy's area gone
}

// --split-crossings (self_intersecting.obj: a sliver through the floor and the ceiling
// light of a closed box): the three crossing faces are cut along the lines where they meet,
// with nothing of their area or material lost, and no crossing is left; the pieces touch.
TEST(Clean, SplitsCrossingsAlongTheirLines) {
  const sc::Scene in = load("self_intersecting.obj");
  ASSERT_EQ(sc::validate(in).self_crossings, 2u);
  const sc::CleanResult c = sc::clean(in, {0, true});
  EXPECT_EQ(c.counts.split_faces, 3u);
  EXPECT_GT(c.counts.split_pieces, 6u);
  EXPECT_EQ(c.counts.split_left, 0u);
  EXPECT_TRUE(c.counts.split_error.empty()) << c.counts.split_error;
  const sc::ValidationReport after = sc::validate(c.scene);
  EXPECT_EQ(after.self_crossings, 0u);
  EXPECT_EQ(after.coincident_faces, 0u);
  EXPECT_GT(after.self_touchings, 0u);
  // Area per material, to the rounding of the cut points (1e-12 of the box's 6 m^2).
  auto area_of = [](const sc::Scene& s, std::uint32_t m) {
    double a = 0;
    for (std::size_t t = 0; t < s.triangle_count(); ++t)
      if (s.triangle_material()[t] == m) a += s.area()[t];
    return a;
  };
  for (std::uint32_t m = 0; m < in.materials().size(); ++m) EXPECT_NEAR(area_of(c.scene, m), area_of(in, m), 1e-12) << m;
  // Without the option nothing is cut.
  EXPECT_EQ(sc::clean(in).counts.split_faces, 0u);
}

// --split-crossings cuts faces overlapping in one plane too: their common part becomes
// the same pieces twice, and the later face's copy is kept (coincident.obj: the floor's
// copy goes, the light decal stays, with all its area); no face is left coincident, and
// the sheet's two sides stay back to back.
TEST(Clean, SplitsOverlapsAndKeepsTheLaterFace) {
  const sc::Scene in = load("coincident.obj");
  const sc::CleanResult c = sc::clean(in, {0, true});
  EXPECT_EQ(c.counts.split_left, 0u);
  EXPECT_EQ(c.counts.coincident_left, 0u);
  EXPECT_EQ(sc::validate(c.scene).coincident_faces, 0u);
  EXPECT_EQ(sc::validate(c.scene).back_to_back_faces, 2u);
  auto area_of = [](const sc::Scene& s, const std::string& name) {
    double a = 0;
    for (std::size_t t = 0; t < s.triangle_count(); ++t)
      if (s.material_of(t).name == name) a += s.area()[t];
    return a;
  };
  EXPECT_NEAR(area_of(c.scene, "light"), area_of(in, "light"), 1e-12);  // the ceiling and the decal
  // The floor's copy (0.245 m^2) and the part under the decal (0.045 m^2) are gone.
  EXPECT_NEAR(area_of(c.scene, "white"), area_of(in, "white") - 0.245 - 0.045, 1e-12);
}

// A face through two that overlap in one plane (crossing_coplanar.obj: CGAL 5.5's
// autorefine refused it as a "Non-handled triple intersection"): each face is cut along
// all the others' lines, the earlier plane face's part under the later is dropped, and
// nothing crosses or coincides after.
TEST(Clean, CutsAFaceThroughTwoThatOverlap) {
  const sc::Scene in = load("crossing_coplanar.obj");
  const sc::ValidationReport before = sc::validate(in);
  ASSERT_EQ(before.self_crossings, 2u);
  ASSERT_EQ(before.coincident_faces, 2u);
  const sc::CleanResult c = sc::clean(in, {0, true});
  EXPECT_EQ(c.counts.split_faces, 3u);
  EXPECT_EQ(c.counts.split_left, 0u);
  EXPECT_GT(c.counts.split_covered, 0u);
  const sc::ValidationReport after = sc::validate(c.scene);
  EXPECT_EQ(after.self_crossings, 0u);
  EXPECT_EQ(after.coincident_faces, 0u);
  // The two plane faces (2 m^2 each) share 0.5 m^2 (the triangle 0.5 < x, y, x + y < 2),
  // which the earlier loses; the upright face keeps its 6 m^2, cut. To the cut points'
  // rounding (1e-16 of coordinates of order 1).
  EXPECT_NEAR(c.scene.total_area(), 2 - 0.5 + 2 + 6, 1e-12);
}

TEST(Clean, OutwardObjectStaysOutward) {
  const sc::Scene tetra = load("tetra.off");
  const sc::CleanResult c = sc::clean(tetra);
  EXPECT_EQ(c.counts.flipped_faces, 0u);
  for (std::size_t t = 0; t < 4; ++t) EXPECT_EQ(c.scene.normal()[t], tetra.normal()[t]);
}

TEST(WriteMesh, ObjRoundTripKeepsGeometryAndMaterials) {
  const sc::Scene in = load("materials.obj");
  const auto dir = std::filesystem::temp_directory_path() / "qmcrad_write_test";
  std::filesystem::create_directories(dir);
  const std::string out = (dir / "out.obj").string();
  sc::write_mesh(in, out);
  const sc::Scene back = sc::load_scene(out).scene;
  EXPECT_EQ(back.fingerprint(), in.fingerprint());  // %.17g round-trips every double
  EXPECT_TRUE(std::filesystem::exists(dir / "out.mtl"));
  EXPECT_FALSE(std::filesystem::exists(dir / "out.obj.tmp"));
  // PLY carries colours only: a scene with lights is refused.
  EXPECT_THROW(sc::write_mesh(in, (dir / "out.ply").string()), sc::SceneError);
  const sc::Scene plain = load("cube.obj");
  sc::write_mesh(plain, (dir / "cube.ply").string());
  const sc::MeshData ply = sc::read_mesh((dir / "cube.ply").string(), true);
  EXPECT_EQ(ply.triangles.size(), 12u);
  EXPECT_NEAR(ply.materials[ply.triangle_material[0]].reflectance.r, 179.0 / 255, 1e-12);  // 0.7 -> 179
  std::filesystem::remove_all(dir);
}

// Welding at coordinates whose grid cells are past a 64-bit integer (1e20 over a 1e-6
// tolerance): the cells are clamped and hashed in unsigned arithmetic (a signed product
// overflowed there, found by fuzzing), and the distance test still decides.
TEST(Validate, FarCoordinatesWeldByDistance) {
  sc::SceneDescription s_d;
  const double far = 1e20;
  // Two triangles sharing an edge, with the shared corners given twice.
  s_d.vertices = {{far, 0, 0}, {far, 1e15, 0}, {far, 0, 1e15}, {far, 1e15, 0}, {far, 0, 1e15}, {far, 1e15, 1e15}};
  s_d.triangles = {{0, 1, 2}, {3, 5, 4}};
  s_d.materials.push_back({});
  s_d.triangle_material = {0, 0};
  sc::Scene s(std::move(s_d));
  sc::ValidationOptions o;
  o.weld_tolerance = 1e-6;
  const auto r = sc::validate(s, o);
  EXPECT_EQ(r.duplicate_vertices, 2u);
  EXPECT_EQ(r.boundary_edges, 4u);  // the shared edge is interior once welded
}
