// Textured surfaces in both passes against analytic answers: a floor whose albedo texture
// has four values, under a point light, through glTF and through OBJ's map_Kd (their two
// texture-coordinate conventions); a quad emitting a texture, seen face-on; the textured
// furnace, where albedo and emission textures vary and the radiance does not.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "qmcrad/scene/export.hpp"
#include "qmcrad/scene/import.hpp"
#include "qmcrad/solver/export.hpp"
#include "qmcrad/solver/render.hpp"

#include "helpers.hpp"

namespace sc = qmcrad::scene;
namespace sv = qmcrad::solver;
namespace qmc = qmcrad::qmc;
using std::numbers::pi;

namespace {

double linear(int code) {
  const double c = code / 255.0;
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

// floor.png's quadrants (make_textures.py), as the image shows them: top left, top right,
// bottom left, bottom right; the floor spans [-1, 1]^2 in z = 0 with the image's top at +y.
sc::Color floor_albedo(double x, double y) {
  const int codes[4][3] = {{200, 60, 60}, {60, 200, 60}, {60, 60, 200}, {128, 128, 128}};
  const int q = (y > 0 ? 0 : 2) + (x > 0 ? 1 : 0);
  return {linear(codes[q][0]), linear(codes[q][1]), linear(codes[q][2])};
}

// The lamp, 1 W/sr per channel, off the centre: each quadrant receives a different power,
// so the absorbed total tells a texture from its mean.
constexpr double kLampX = 0.4, kLampY = 0.3, kHeight = 1.0;

sc::Scene lit_floor(const std::string& file) {
  sc::SceneDescription s_d = sc::load_scene(std::string(QMCRAD_SCENE_FIXTURES) + "textures/" + file).scene.description();
  sc::Light lamp;
  lamp.kind = sc::Light::Kind::Point;
  lamp.position = {kLampX, kLampY, kHeight};
  lamp.intensity = {1, 1, 1};
  s_d.light_sources.push_back(lamp);
  sc::Scene s(std::move(s_d));
  return s;
}

// E at (x, y, 0): I cos / r^2 = I h / r^3.
double irradiance(double x, double y) {
  const double dx = x - kLampX, dy = y - kLampY;
  const double r = std::sqrt(dx * dx + dy * dy + kHeight * kHeight);
  return kHeight / (r * r * r);
}

// The camera above the floor (2.5 m up, looking down, +y up, 40 degrees), size x size.
sc::Camera from_above(std::uint32_t size) {
  sc::Camera cam;
  cam.eye = {0, 0, 2.5};
  cam.look_at = {0, 0, 0};
  cam.up = {0, 1, 0};
  cam.fov_y = 40;  // the floor fills the view: 2.5 tan 20 = 0.91 m each way
  cam.width = cam.height = size;
  return cam;
}

// f(x, y, pixel) for each pixel of img (of from_above) whose centre sees the floor at
// (x, y) farther than margin from both seams (x = 0 and y = 0); how many.
template <class F>
int for_floor_pixels(const sv::RenderedImage& img, double margin, F f) {
  const double half = 2.5 * std::tan(20 * pi / 180);
  int n = 0;
  for (std::uint32_t j = 0; j < img.height; ++j)
    for (std::uint32_t i = 0; i < img.width; ++i) {
      const double x = (2 * (i + 0.5) / img.width - 1) * half, y = (1 - 2 * (j + 0.5) / img.height) * half;
      if (std::abs(x) < margin || std::abs(y) < margin) continue;
      f(x, y, &img.rgb[3 * (j * img.width + i)]);
      ++n;
    }
  return n;
}

}  // namespace

class TexturedFloor : public ::testing::TestWithParam<const char*> {};

TEST_P(TexturedFloor, RendersAlbedoTimesIrradianceOverPi) {
  const sc::Scene s = lit_floor(GetParam());
  const sc::RayCaster caster(s);
  const sv::Solution sol = qmcrad::test::solve(s, qmc::SequenceKind::Sobol, 20000, 2);
  sv::RenderOptions o;
  o.spp = 16;
  const sv::RenderedImage img = sv::render(s, caster, sol, from_above(64), o);
  // Away from the seams (two texels, 1/16 m, either side of x = 0 and y = 0, past the
  // pixel's own footprint of 0.03 m), the pixel is the quadrant's rho times E / pi: the
  // light is a point (one exact shadow ray), the gather rays escape (nothing else is in
  // the scene), and E varies by under 0.1% across a pixel, so 1% is the bound
  // with room for nothing but a wrong albedo, orientation or decode.
  double worst = 0;
  const int checked = for_floor_pixels(img, 0.0625 + 0.03, [&](double x, double y, const float* px) {
    const sc::Color want = floor_albedo(x, y) * (irradiance(x, y) / pi);
    const double got[3] = {px[0], px[1], px[2]}, w[3] = {want.r, want.g, want.b};
    for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(got[c] / w[c] - 1));
  });
  EXPECT_GT(checked, 2500);
  EXPECT_LT(worst, 0.01) << GetParam();
}

TEST_P(TexturedFloor, ParticlesAreAbsorbedAsTheTexelsSay) {
  // The particle pass reflects with the texel's albedo: what the floor absorbs is the
  // integral of (1 - rho(x)) E(x) over it, here by the midpoint rule on 512^2 cells
  // (the quadrants' edges lie on cell edges, so it is exact to 1e-6 of E's curvature).
  const sc::Scene s = lit_floor(GetParam());
  const sv::Solution sol = qmcrad::test::solve(s, qmc::SequenceKind::Sobol, 1 << 20, 1);
  const int n = 512;
  double want[3] = {0, 0, 0};
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) {
      const double x = -1 + (a + 0.5) * 2.0 / n, y = -1 + (b + 0.5) * 2.0 / n;
      const sc::Color rho = floor_albedo(x, y);
      const double e = irradiance(x, y) * (4.0 / (n * n));
      want[0] += (1 - rho.r) * e, want[1] += (1 - rho.g) * e, want[2] += (1 - rho.b) * e;
    }
  const double power[3] = {sol.total_power.r, sol.total_power.g, sol.total_power.b};
  for (int c = 0; c < 3; ++c) {
    const double got = static_cast<double>(sol.tallies.absorbed[static_cast<std::size_t>(c)]) / sv::kPowerScale * power[c] /
                       static_cast<double>(sol.tallies.paths);
    // 2^20 Sobol paths of a point light onto a plane: the estimate's error is O(1e-4) of it.
    EXPECT_NEAR(got / want[c], 1.0, 2e-3) << GetParam() << " channel " << c;
  }
}

INSTANTIATE_TEST_SUITE_P(GltfAndObj, TexturedFloor, ::testing::Values("floor.gltf", "floor.obj"));

namespace {

sc::Scene fixture_scene(const std::string& file) {
  return sc::load_scene(std::string(QMCRAD_SCENE_FIXTURES) + "textures/" + file).scene;
}

}  // namespace

class EmissionTexture : public ::testing::TestWithParam<const char*> {};

TEST_P(EmissionTexture, AQuadSeenFaceOnShowsItsTexture) {
  // glow: the floor quad, black, emitting floor.png times 1 (glTF emissiveTexture, OBJ
  // map_Ke). Seen from above with +y up, every pixel away from the seams is its quadrant's
  // linear value, exactly: nothing else lights or is lit.
  const sc::Scene s = fixture_scene(GetParam());
  const sc::RayCaster caster(s);
  const sv::Solution sol = qmcrad::test::solve(s, qmc::SequenceKind::Sobol, 4096, 1);
  sv::RenderOptions o;
  o.spp = 4;
  const sv::RenderedImage img = sv::render(s, caster, sol, from_above(32), o);
  const int checked = for_floor_pixels(img, 0.0625 + 0.06, [&](double x, double y, const float* px) {
    const sc::Color want = floor_albedo(x, y);
    // Float pixels: 1e-6 is their rounding.
    EXPECT_NEAR(px[0], want.r, 1e-6) << GetParam() << " at " << x << ", " << y;
    EXPECT_NEAR(px[1], want.g, 1e-6) << GetParam() << " at " << x << ", " << y;
    EXPECT_NEAR(px[2], want.b, 1e-6) << GetParam() << " at " << x << ", " << y;
  });
  EXPECT_GT(checked, 500);
}

INSTANTIATE_TEST_SUITE_P(GltfAndObj, EmissionTexture, ::testing::Values("glow.gltf", "glow.obj"));

TEST(TexturedFurnace, BothPassesAndTheImageAreC) {
  // furnace.gltf (make_textures.py): a closed cube whose albedo is F T(x) and emission
  // C (1 - F T(x)) for a checker T: the radiance is C = 0.5 everywhere.
  const sc::Scene s = fixture_scene("furnace.gltf");
  ASSERT_TRUE(s.material_of(0).reflectance_map && s.material_of(0).emission_map);
  const double c = 0.5;
  const sv::Solution sol = qmcrad::test::solve(s, qmc::SequenceKind::Sobol, 1 << 18, 60, 2, sv::Termination::Roulette);
  // Each triangle's mean radiance: emitted (the texture's mean) plus reflected. Over this
  // run and four Owen-scrambled ones (seeds 1-4) the worst triangle was 0.20-0.31% off and
  // the mean at most 0.046%: 1% and 0.2% are three or four times those.
  for (std::size_t t = 0; t < s.triangle_count(); ++t)
    EXPECT_NEAR(sol.emitted[t].g + sol.reflected[t].g, c, 0.01 * c) << "triangle " << t;
  EXPECT_NEAR(qmcrad::test::mean_radiance(s, sol).g, c, 0.002 * c);
  // The image from the centre: emission, direct light from the 12 textured emitters and
  // gather rays into the solution, each point's rho(x) from the texture.
  const sc::RayCaster caster(s);
  sc::Camera cam;
  cam.eye = {0.5, 0.5, 0.5};
  cam.look_at = {0.5, 0.5, 0};
  cam.fov_y = 80;
  cam.width = cam.height = 24;
  sv::RenderOptions o;
  o.spp = 16;
  const sv::RenderedImage img = sv::render(s, caster, sol, cam, o);
  double sum = 0, worst = 0;
  for (std::size_t k = 1; k < img.rgb.size(); k += 3) {
    sum += static_cast<double>(img.rgb[k]);
    worst = std::max(worst, std::abs(static_cast<double>(img.rgb[k]) - c));
  }
  // The mean of 576 pixels was 0.008% off and the worst pixel 2.8% (16 samples, each with
  // one light sample and the default gather rays): 0.3% and 5%.
  const double mean = sum / static_cast<double>(img.rgb.size() / 3);
  EXPECT_NEAR(mean, c, 0.003 * c);
  EXPECT_LT(worst, 0.05 * c);
}

class CutOut : public ::testing::TestWithParam<const char*> {};

TEST_P(CutOut, LightPassesWhereTheSheetIsClearOnly) {
  // sheet (make_textures.py): a floor (0.5) of four triangles and, 0.5 m above it, a black
  // sheet cut out over x < 0 (glTF alphaMode MASK; OBJ map_d), under a lamp at (0, 0, 1)
  // of 1 W/sr: the floor is lit as if nothing were there for x < 0 and dark for x > 0 (the
  // cut's shadow falls on x = 0). The black sheet reflects nothing, so direct light is all.
  const sc::Scene sheet = fixture_scene(GetParam());
  ASSERT_TRUE(sheet.has_cut_outs());
  sc::SceneDescription s_d = sheet.description();
  sc::Light lamp;
  lamp.kind = sc::Light::Kind::Point;
  lamp.position = {0, 0, 1};
  lamp.intensity = {1, 1, 1};
  s_d.light_sources.push_back(lamp);
  sc::Scene s(std::move(s_d));
  const sc::RayCaster caster(s);
  auto e = [](double x, double y) { return 1.0 / std::pow(x * x + y * y + 1, 1.5); };  // I h / r^3
  const sv::Solution sol = qmcrad::test::solve(s, qmc::SequenceKind::Sobol, 1 << 18, 2);

  // The particle pass: the floor's triangles over x > 0 receive nothing, those over x < 0
  // the lamp's flux onto [-1, 0] x [-1, 1] (midpoint rule, 400^2 cells: 1e-6 of it).
  double want = 0;
  for (int a = 0; a < 400; ++a)
    for (int b = 0; b < 800; ++b) want += e(-1 + (a + 0.5) / 400, -1 + (b + 0.5) / 400) / (400.0 * 400.0);
  double left = 0, right = 0;
  for (std::uint32_t t = 0; t < s.triangle_count(); ++t) {
    if (s.material_of(t).mask) continue;
    const double x = (s.vertex(t, 0).x + s.vertex(t, 1).x + s.vertex(t, 2).x) / 3;
    (x < 0 ? left : right) += sv::incoming_power(sol, t, 1);
  }
  EXPECT_EQ(right, 0.0) << GetParam();
  // 2^18 Sobol paths, 4% of them onto the lit half: its QMC error is O(1e-3).
  EXPECT_NEAR(left / want, 1.0, 3e-3) << GetParam();

  // Irradiance at points (--points): exact for a point light, zero in the shadow.
  std::vector<sv::IrradiancePoint> points;
  for (const double x : {-0.9, -0.5, -0.1, 0.1, 0.5, 0.9})
    for (const double y : {-0.6, 0.0, 0.7}) points.push_back({{x, y, 0}, {0, 0, 1}});
  sv::RenderOptions o;
  const std::vector<sv::PointIrradiance> got = sv::irradiance_at(s, caster, sol, points, o);
  for (std::size_t k = 0; k < points.size(); ++k) {
    const double x = points[k].x.x, y = points[k].x.y;
    const double expected = x < 0 ? e(x, y) : 0.0;
    EXPECT_NEAR(got[k].total().g, expected, 1e-9 * e(x, y)) << GetParam() << " at " << x << ", " << y;
  }

  // The image from above: through the clear half the floor, rho E / pi; the opaque half
  // is the black sheet. Pixels within 0.07 m of the cut (a texel of bilinear alpha and a
  // pixel's footprint, at the sheet's 0.8 scale) are left out.
  o.spp = 4;
  const sv::RenderedImage img = sv::render(s, caster, sol, from_above(32), o);
  int lit = 0, dark = 0;
  for_floor_pixels(img, 0, [&](double x, double y, const float* px) {
    const double g = px[1];
    if (x < -0.07) {
      EXPECT_NEAR(g / (0.5 * e(x, y) / pi), 1.0, 0.01) << GetParam() << " at " << x << ", " << y;
      ++lit;
    } else if (x > 0.07) {
      EXPECT_EQ(g, 0.0) << GetParam() << " at " << x << ", " << y;
      ++dark;
    }
  });
  EXPECT_GT(lit, 400);
  EXPECT_GT(dark, 400);
}

INSTANTIATE_TEST_SUITE_P(GltfAndObj, CutOut, ::testing::Values("sheet.gltf", "sheet.obj"));

TEST(TexturedExport, KeepsTheTextureUnderTheLight) {
  // The glTF export of a textured solution: an unlit material with the texture, its own
  // vertices with TEXCOORD_0 (the texture upright as in the scene), COLOR_0 the incident
  // light, so that what a viewer shows is texture x light. Read back by read_gltf, the
  // texture lies where it lay.
  const sc::Scene s = lit_floor("floor.obj");
  const sv::Solution sol = qmcrad::test::solve(s, qmc::SequenceKind::Sobol, 1 << 14, 1);
  const sc::GltfExport e = sv::solution_gltf(sol, s);
  ASSERT_EQ(e.textures.size(), 1u);
  ASSERT_EQ(e.texcoords.size(), e.positions.size());
  EXPECT_EQ(e.textures[0].image->mime_type, "image/png");  // the file's own bytes
  const auto dir = std::filesystem::temp_directory_path() / "qmcrad_texture_export_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "floor.glb").string();
  sc::write_glb(e, path);
  const sc::Scene back = sc::load_scene(path).scene;
  ASSERT_TRUE(back.material_of(0).reflectance_map.has_value());
  for (const auto& [x, y] : {std::pair{-0.5, 0.5}, {0.5, 0.5}, {-0.5, -0.5}, {0.5, -0.5}}) {
    // The triangle of back holding (x, y) and the texture there (unlit base colour 1).
    bool found = false;
    for (std::size_t t = 0; t < back.triangle_count() && !found; ++t) {
      const sc::Vec3 a = back.vertex(t, 0), b = back.vertex(t, 1), c = back.vertex(t, 2);
      const double d = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
      const double b1 = ((x - a.x) * (c.y - a.y) - (c.x - a.x) * (y - a.y)) / d;
      const double b2 = ((b.x - a.x) * (y - a.y) - (x - a.x) * (b.y - a.y)) / d;
      if (b1 < 0 || b2 < 0 || b1 + b2 > 1) continue;
      found = true;
      const sc::Color got = back.reflectance_at(t, b1, b2), want = floor_albedo(x, y);
      EXPECT_NEAR(got.r, want.r, 1e-12) << x << ", " << y;
      EXPECT_NEAR(got.g, want.g, 1e-12) << x << ", " << y;
      EXPECT_NEAR(got.b, want.b, 1e-12) << x << ", " << y;
    }
    EXPECT_TRUE(found) << x << ", " << y;
  }
  // COLOR_0 of the textured vertices: E / pi over the colour scale, where E is the
  // solution's smooth irradiance (_IRRADIANCE).
  const auto& irr = e.vertex_attributes[1];
  ASSERT_EQ(irr.first, "_IRRADIANCE");
  double ratio = -1;
  for (std::size_t v = 0; v < e.positions.size(); ++v) {
    if (!(irr.second[v].g > 0)) continue;
    const double r = e.vertex_colors[v].g / (irr.second[v].g / pi);
    if (ratio < 0) ratio = r;
    EXPECT_NEAR(r, ratio, 1e-9 * ratio);  // one scale for every vertex
  }
  EXPECT_GT(ratio, 0);
  std::filesystem::remove_all(dir);
}
