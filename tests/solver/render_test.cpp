// The gather pass against what is known: the furnace, an analytic irradiance, mirrors,
// neighbour reuse, determinism.

#include "qmcrad/solver/render.hpp"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "qmcrad/scene/import.hpp"
#include "qmcrad/solver/walk.hpp"

#include "helpers.hpp"

namespace sc = qmcrad::scene;
namespace sv = qmcrad::solver;
namespace qmc = qmcrad::qmc;

namespace {

// The render tests' particle passes: Sobol.
sv::Solution solve(const sc::Scene& s, std::uint64_t paths, std::uint32_t bounces) {
  return qmcrad::test::solve(s, qmc::SequenceKind::Sobol, paths, bounces);
}

double mean(const std::vector<float>& rgb, int channel) {
  double m = 0;
  for (std::size_t k = static_cast<std::size_t>(channel); k < rgb.size(); k += 3) m += static_cast<double>(rgb[k]);
  return m / static_cast<double>(rgb.size() / 3);
}

sc::Camera camera(sc::Vec3 eye, sc::Vec3 at, double fov, std::uint32_t size, sc::Vec3 up = {0, 1, 0}) {
  sc::Camera c;
  c.eye = eye;
  c.look_at = at;
  c.up = up;
  c.fov_y = fov;
  c.width = c.height = size;
  return c;
}

// The analytic furnace cube (L = 1 everywhere) and its solution of 10^6 paths, M = 29,
// made once for the tests that render it.
const sc::Scene& furnace_cube() {
  static const sc::Scene cube = [] {
    sc::Scene c = qmcrad::test::data_scene("cube");
    sc::make_analytic(c, {0.5, 0.5, 0.5}, {0.5, 0.5, 0.5});
    return c;
  }();
  return cube;
}
const sv::Solution& furnace_solution() {
  static const sv::Solution sol = solve(furnace_cube(), 1000000, 29);
  return sol;
}

}  // namespace

TEST(Render, FurnaceIsOneInEveryPixel) {
  const sc::Scene& cube = furnace_cube();
  const sv::Solution& sol = furnace_solution();
  const sc::RayCaster caster(cube);
  // Every light (all 12 wall triangles emit) at every eye sample, 16 stratified
  // solid-angle samples each: L0 = 0.5 exactly; direct = 0.25 to ~1e-3 (a smooth
  // integral over a (0,2)-net of 16); indirect = rho x L_A ~ 0.25 (the solution's
  // per-triangle error at 10^6 paths is ~1e-3; 16 x 4 x 9 gather rays average it).
  const auto img = sv::render(cube, caster, sol, cube.cameras()[0],
                              {.width = 32,
                               .height = 32,
                               .spp = 4,
                               .gather = 16,
                               .light_samples = 16,
                               .light_choice = sv::LightChoice::All,
                               .threads = 2});
  double worst = 0;
  for (float v : img.rgb) worst = std::max(worst, std::abs(static_cast<double>(v) - 1.0));
  EXPECT_LT(worst, 0.03);
  EXPECT_NEAR(mean(img.rgb, 0), 1.0, 3e-3);
  EXPECT_EQ(img.stats.pixels, 1024u);
  EXPECT_EQ(img.stats.eye_rays, 1024u * 4);
  RecordProperty("worst_pixel_error", std::to_string(worst));
  // The paper's per-pixel light permutation: exact on average (the mean over 1024 pixels
  // to 3e-3) and in the median pixel (to 2%), with a tail where lights change fast.
  const auto perm = sv::render(cube, caster, sol, cube.cameras()[0],
                               {.width = 32,
                                .height = 32,
                                .spp = 12,
                                .gather = 16,
                                .light_samples = 4,
                                .light_choice = sv::LightChoice::Permutation,
                                .threads = 2});
  EXPECT_NEAR(mean(perm.rgb, 0), 1.0, 3e-3);
  std::vector<double> err;
  for (std::size_t k = 0; k < perm.rgb.size(); k += 3) err.push_back(std::abs(static_cast<double>(perm.rgb[k]) - 1.0));
  std::sort(err.begin(), err.end());
  EXPECT_LT(err[err.size() / 2], 0.02);
}

TEST(Render, IrradianceInTheFurnaceIsPiInEveryPixel) {
  // Irradiance mode: E / pi per pixel, the surface's reflectance taken as 1 and its
  // emission left out. In the furnace every surface receives L = 1 from its hemisphere:
  // E = pi, the pixel 1 (the direct part, 0.5, from every light; the gathered part, the
  // solution's L_A = 0.5), as the radiance image is but for a different split; the
  // tolerances are those of FurnaceIsOneInEveryPixel, the gather carrying twice the weight.
  const sc::Scene& cube = furnace_cube();
  const sv::Solution& sol = furnace_solution();
  const sc::RayCaster caster(cube);
  const auto img = sv::render(cube, caster, sol, cube.cameras()[0],
                              {.width = 32,
                               .height = 32,
                               .spp = 4,
                               .gather = 16,
                               .light_samples = 16,
                               .light_choice = sv::LightChoice::All,
                               .irradiance = true,
                               .threads = 2});
  double worst = 0;
  for (float v : img.rgb) worst = std::max(worst, std::abs(static_cast<double>(v) - 1.0));
  EXPECT_LT(worst, 0.05);
  EXPECT_NEAR(mean(img.rgb, 0), 1.0, 5e-3);
  // With a reflectance of 0.5 the radiance of a non-emitting view would be half of it:
  // irradiance does not depend on the surface's own reflectance or emission.
  sc::SceneDescription dark_d = cube.description();
  for (sc::Material& m : dark_d.materials) m.reflectance = {0.1, 0.1, 0.1};
  sc::Scene dark(std::move(dark_d));
  const auto same = sv::render(dark, caster, sol, cube.cameras()[0],
                               {.width = 8,
                                .height = 8,
                                .spp = 4,
                                .gather = 16,
                                .light_samples = 16,
                                .light_choice = sv::LightChoice::All,
                                .irradiance = true,
                                .threads = 2});
  const auto ref = sv::render(cube, caster, sol, cube.cameras()[0],
                              {.width = 8,
                               .height = 8,
                               .spp = 4,
                               .gather = 16,
                               .light_samples = 16,
                               .light_choice = sv::LightChoice::All,
                               .irradiance = true,
                               .threads = 2});
  EXPECT_EQ(same.rgb, ref.rgb);
}

TEST(Render, DirectLightMatchesTheFormFactor) {
  // A unit-size square light (L0 = 1, facing down) 1 above a large floor (rho = 0.5); a
  // camera between them looks straight down at the point under the light's centre. The
  // floor's radiance there is rho L0 F with F the point-to-square form factor (four
  // corner rectangles of X = Y = 1/2). A 2-degree view keeps F constant to 1e-4.
  sc::SceneDescription s_d;
  s_d.vertices = {{-50, 0, -50},   {50, 0, -50},   {50, 0, 50},   {-50, 0, 50},
                  {-0.5, 1, -0.5}, {0.5, 1, -0.5}, {0.5, 1, 0.5}, {-0.5, 1, 0.5}};
  s_d.triangles = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}};
  s_d.materials = {{"floor", sc::MaterialKind::Diffuse, {0.5, 0.5, 0.5}, {}},
                   {"lamp", sc::MaterialKind::Diffuse, {0, 0, 0}, {1, 1, 1}}};
  s_d.triangle_material = {0, 0, 1, 1};
  sc::Scene s(std::move(s_d));
  ASSERT_GT(s.normal()[0].y, 0);
  ASSERT_LT(s.normal()[2].y, 0);
  sv::Solution zero;
  zero.emitted.assign(4, {});
  zero.reflected.assign(4, {});
  zero.reflected_back.assign(4, {});
  const sc::RayCaster caster(s);
  const auto img = sv::render(s, caster, zero, camera({0, 0.5, 0}, {0, 0, 0}, 2, 32, {0, 0, 1}),
                              {.spp = 16, .gather = 0, .indirect = false, .threads = 2});
  const double x = 0.5, f = 4 / (2 * M_PI) * 2 * (x / std::sqrt(1 + x * x) * std::atan(x / std::sqrt(1 + x * x)));
  // 32 x 32 pixels x 16 samples of the light: relative noise ~1e-2 / sqrt(1024); 1e-3.
  EXPECT_NEAR(mean(img.rgb, 1), 0.5 * f, 1e-3);
}

TEST(Render, MirrorShowsTheWallItFaces) {
  // A closed box: the x = 0 wall a mirror (reflectance 0.9), the x = 1 wall emits red,
  // everything black. Looking at the mirror shows 0.9 x the red wall.
  const sc::Scene cube = qmcrad::test::data_scene("cube");
  sc::SceneDescription s_d = cube.description();
  s_d.materials = {{"black", sc::MaterialKind::Diffuse, {0, 0, 0}, {}},
                   {"red", sc::MaterialKind::Diffuse, {0, 0, 0}, {1, 0, 0}},
                   {"mirror", sc::MaterialKind::Mirror, {0.9, 0.9, 0.9}, {}}};
  for (std::size_t t = 0; t < cube.triangle_count(); ++t)
    s_d.triangle_material[t] = cube.normal()[t].x > 0.5 ? 2u : cube.normal()[t].x < -0.5 ? 1u : 0u;
  sc::Scene s(std::move(s_d));
  const auto sol = solve(s, 10000, 4);
  const sc::RayCaster caster(s);
  const auto img = sv::render(s, caster, sol, camera({0.8, 0.5, 0.5}, {0, 0.5, 0.5}, 20, 16), {.spp = 4, .gather = 4});
  EXPECT_NEAR(mean(img.rgb, 0), 0.9, 1e-6);
  EXPECT_NEAR(mean(img.rgb, 1), 0.0, 1e-9);
}

TEST(Render, NeighbourReuseLowersVarianceKeepsMeanAndEdges) {
  // The office wall, indirect light only: reuse averages 9 pixels' gather rays.
  const sc::Scene s = qmcrad::test::data_scene("office");
  const auto sol = solve(s, 200000, 8);
  const sc::RayCaster caster(s);
  const auto cam = camera({2.5, 1.5, 2.0}, {2.5, 1.5, 4.0}, 20, 32);  // the back wall, head on
  sv::RenderOptions o{.spp = 4, .gather = 8, .direct = false, .threads = 2};
  const auto with = sv::render(s, caster, sol, cam, o);
  o.neighbours = false;
  const auto without = sv::render(s, caster, sol, cam, o);
  auto variance = [](const std::vector<float>& v) {
    const double m = mean(v, 1);
    double var = 0;
    for (std::size_t k = 1; k < v.size(); k += 3) var += (static_cast<double>(v[k]) - m) * (static_cast<double>(v[k]) - m);
    return var / static_cast<double>(v.size() / 3);
  };
  EXPECT_LT(variance(with.rgb), variance(without.rgb) / 3);  // ~9x more gather rays
  EXPECT_NEAR(mean(with.rgb, 1), mean(without.rgb, 1), 0.02 * mean(without.rgb, 1));
  // No blur across an edge: a wall of two triangles, rho 0.8 and 0.1. A pixel's indirect
  // light is its own triangle's rho times gathered radiance, so the dark side's pixels
  // never rise towards the bright side's.
  sc::SceneDescription two_d = s.description();
  two_d.materials.push_back({"bright", sc::MaterialKind::Diffuse, {0.8, 0.8, 0.8}, {}});
  two_d.materials.push_back({"dark", sc::MaterialKind::Diffuse, {0.1, 0.1, 0.1}, {}});
  const auto hit = caster.intersect({cam.eye, cam.look_at - cam.eye});
  ASSERT_TRUE(hit.hit());
  two_d.triangle_material[hit.triangle] = static_cast<std::uint32_t>(two_d.materials.size() - 2);
  two_d.triangle_material[hit.triangle ^ 1] = static_cast<std::uint32_t>(two_d.materials.size() - 1);  // its quad partner
  sc::Scene two(std::move(two_d));
  const sc::RayCaster caster2(two);
  const auto edge = sv::render(two, caster2, sol, cam, {.spp = 4, .gather = 8, .direct = false, .threads = 2});
  double lo = 1e9, hi = 0;
  for (std::size_t k = 1; k < edge.rgb.size(); k += 3) {
    lo = std::min(lo, static_cast<double>(edge.rgb[k]));
    hi = std::max(hi, static_cast<double>(edge.rgb[k]));
  }
  int between = 0;  // pixels neither near the dark level nor near the bright one
  for (std::size_t k = 1; k < edge.rgb.size(); k += 3)
    if (static_cast<double>(edge.rgb[k]) > 2.5 * lo && static_cast<double>(edge.rgb[k]) < 0.5 * hi) ++between;
  EXPECT_LT(between, 32);  // at most the pixels straddling the edge (samples on both sides)
}

TEST(Render, SameImageForAnyThreadCount) {
  const sc::Scene s = qmcrad::test::data_scene("cornell-box-mirror");
  const auto sol = solve(s, 20000, 6);
  const sc::RayCaster caster(s);
  const auto one = sv::render(s, caster, sol, s.cameras()[0], {.width = 24, .height = 24, .spp = 2, .gather = 4, .threads = 1});
  const auto three = sv::render(s, caster, sol, s.cameras()[0], {.width = 24, .height = 24, .spp = 2, .gather = 4, .threads = 3});
  EXPECT_EQ(one.rgb, three.rgb);
}

TEST(Render, EveryLightChoiceIsUnbiasedInTheFurnace) {
  // The analytic furnace seen from inside: every pixel is 1, and every one of the 12 wall
  // triangles is a light, so that every shading point has lights meeting its own plane at
  // a corner (the local table's clipping to the tangent plane).
  sc::Scene cube = qmcrad::test::data_scene("cube");
  sc::make_analytic(cube, {0.5, 0.5, 0.5}, {0.5, 0.5, 0.5});
  const auto sol = solve(cube, 200000, 29);
  const sc::RayCaster caster(cube);
  for (const sv::LightChoice c : {sv::LightChoice::Auto, sv::LightChoice::All, sv::LightChoice::Local,
                                  sv::LightChoice::Stratified, sv::LightChoice::Permutation}) {
    const auto img = sv::render(cube, caster, sol, cube.cameras()[0],
                                {.width = 32, .height = 32, .spp = 8, .gather = 4, .light_choice = c, .threads = 2});
    EXPECT_EQ(img.stats.light_choice, c == sv::LightChoice::Auto ? sv::LightChoice::All : c);
    double sq = 0;
    for (std::size_t k = 1; k < img.rgb.size(); k += 3)
      sq += (static_cast<double>(img.rgb[k]) - 1.0) * (static_cast<double>(img.rgb[k]) - 1.0);
    const double rmse = std::sqrt(sq / 1024);
    RecordProperty("rmse_" + std::string(sv::light_choice_name(c)), std::to_string(rmse));
    // The pixels' errors are independent (each pixel has its own scrambling): their mean
    // is within 4 standard errors, rmse / sqrt(1024), plus the solution's 1e-3. A bias
    // (a light the choice never picks where it shines) is 0.2 here.
    EXPECT_NEAR(mean(img.rgb, 1), 1.0, 4 * rmse / 32 + 1e-3) << sv::light_choice_name(c);
    // All (the default here) stratifies each light over the pixel: measured RMSE 0.008,
    // against local 0.035, the permutation 0.061 and stratified 0.092.
    if (c == sv::LightChoice::All) {
      EXPECT_LT(std::sqrt(sq / 1024), 0.012);
    }
  }
}

TEST(Render, AdaptiveOversamplingSpendsItsSamplesOnEdgesAndConverges) {
  const sc::Scene s = qmcrad::test::data_scene("cornell-box");
  const auto sol = solve(s, 20000, 8);
  const sc::RayCaster caster(s);
  const sv::RenderOptions fixed{.width = 24, .height = 24, .spp = 8, .gather = 2, .threads = 2};
  sv::RenderOptions adaptive = fixed;
  adaptive.max_spp = 512;
  adaptive.pixel_error = 0.03;
  const auto a = sv::render(s, caster, sol, s.cameras()[0], adaptive);
  EXPECT_GT(a.stats.rounds, 0u);
  EXPECT_EQ(a.stats.max_spp, 512u);  // the light's edges
  const double mean_spp = static_cast<double>(a.stats.samples) / 576.0;
  EXPECT_LT(mean_spp, 128.0);                    // the flat walls stop early (512 if every pixel went on)
  EXPECT_EQ(a.stats.eye_rays, a.stats.samples);  // no mirror: one eye ray a sample
  // The same for any thread count.
  adaptive.threads = 3;
  EXPECT_EQ(sv::render(s, caster, sol, s.cameras()[0], adaptive).rgb, a.rgb);
  // Closer to a 2048-sample image than a fixed render with as many samples in all.
  sv::RenderOptions converged = fixed;
  converged.spp = 2048;
  const auto ref = sv::render(s, caster, sol, s.cameras()[0], converged);
  sv::RenderOptions same = fixed;
  same.spp = static_cast<std::uint32_t>(std::ceil(mean_spp));
  const auto f = sv::render(s, caster, sol, s.cameras()[0], same);
  const auto err = [&](const std::vector<float>& img) {
    double sq = 0;
    for (std::size_t k = 0; k < img.size(); ++k) {
      const double d = static_cast<double>(img[k]) - static_cast<double>(ref.rgb[k]);
      sq += d * d;
    }
    return std::sqrt(sq);
  };
  EXPECT_LT(err(a.rgb), 0.5 * err(f.rgb));
  RecordProperty("adaptive_over_fixed", std::to_string(err(a.rgb) / err(f.rgb)));
  // A time budget the first pass already spends does no round: the first pass's image
  // (that of a target no pixel is above).
  sv::RenderOptions budget = fixed;
  budget.max_spp = 512;
  budget.seconds = 1e-9;
  const auto b = sv::render(s, caster, sol, s.cameras()[0], budget);
  EXPECT_EQ(b.stats.rounds, 0u);
  sv::RenderOptions lax = fixed;
  lax.max_spp = 512;
  lax.pixel_error = 1e9;
  EXPECT_EQ(b.rgb, sv::render(s, caster, sol, s.cameras()[0], lax).rgb);
  // Bad settings.
  budget.seconds = -1;
  EXPECT_THROW(sv::render(s, caster, sol, s.cameras()[0], budget), std::invalid_argument);
  adaptive.pixel_error = 0;
  EXPECT_THROW(sv::render(s, caster, sol, s.cameras()[0], adaptive), std::invalid_argument);
  adaptive.pixel_error = 0.03;
  adaptive.max_spp = 70000;
  EXPECT_THROW(sv::render(s, caster, sol, s.cameras()[0], adaptive), std::invalid_argument);
}

TEST(Render, ShadingNormalsSmoothAFacetedSphere) {
  // A UV sphere of 16 x 32 quads filling the view, lit by a square lamp over the camera,
  // direct light only with 64 stratified light samples. Flat facets make the shading a
  // staircase, whose second differences between neighbouring pixels are large at every
  // facet edge; with shading normals (the default crease angle) it is a smooth ramp. The
  // mean stays.
  sc::SceneDescription s_d;
  const int stacks = 16, slices = 32;
  for (int i = 0; i <= stacks; ++i)
    for (int j = 0; j <= slices; ++j) {
      const double theta = M_PI * i / stacks, phi = 2 * M_PI * (j % slices) / slices;
      s_d.vertices.push_back(i == 0 || i == stacks
                                 ? sc::Vec3{0, i == 0 ? 1.0 : -1.0, 0}
                                 : sc::Vec3{std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi)});
    }
  auto at = [&](int i, int j) { return static_cast<std::uint32_t>(i * (slices + 1) + j); };
  for (int i = 0; i < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      if (i > 0) s_d.triangles.push_back({at(i, j), at(i, j + 1), at(i + 1, j)});
      if (i < stacks - 1) s_d.triangles.push_back({at(i, j + 1), at(i + 1, j + 1), at(i + 1, j)});
    }
  const auto sphere = static_cast<std::uint32_t>(s_d.triangles.size());
  const auto base = static_cast<std::uint32_t>(s_d.vertices.size());
  s_d.vertices.insert(s_d.vertices.end(), {{-2, 4, -6}, {2, 4, -6}, {2, 4, -2}, {-2, 4, -2}});
  s_d.triangles.push_back({base, base + 1, base + 2});
  s_d.triangles.push_back({base, base + 2, base + 3});
  s_d.materials = {{"white", sc::MaterialKind::Diffuse, {0.8, 0.8, 0.8}, {}},
                   {"lamp", sc::MaterialKind::Diffuse, {0, 0, 0}, {1, 1, 1}}};
  s_d.triangle_material.assign(s_d.triangles.size(), 0);
  s_d.triangle_material[sphere] = s_d.triangle_material[sphere + 1] = 1;
  sc::Scene s(std::move(s_d));
  ASSERT_LT(s.normal()[sphere].y, 0);  // the lamp faces down
  sv::Solution zero;
  zero.emitted.assign(s.triangle_count(), {});
  zero.reflected.assign(s.triangle_count(), {});
  zero.reflected_back.assign(s.triangle_count(), {});
  const sc::RayCaster caster(s);
  sv::RenderOptions o{.spp = 4, .gather = 0, .light_samples = 64, .indirect = false, .threads = 2};
  const sc::Camera cam = camera({0, 0, -3}, {0, 0, 0}, 24, 48);
  const auto smooth = sv::render(s, caster, zero, cam, o);
  o.crease_angle = 0;
  const auto flat = sv::render(s, caster, zero, cam, o);
  const auto variation = [](const sv::RenderedImage& img) {
    double sum = 0;
    for (std::uint32_t y = 8; y < 40; ++y)  // the middle of the sphere's disc
      for (std::uint32_t x = 8; x + 2 < 40; ++x) {
        const std::size_t p = 3 * (std::size_t{y} * img.width + x);
        sum += std::abs(static_cast<double>(img.rgb[p + 1]) - 2 * static_cast<double>(img.rgb[p + 4]) +
                        static_cast<double>(img.rgb[p + 7]));
      }
    return sum;
  };
  RecordProperty("variation_ratio", std::to_string(variation(smooth) / variation(flat)));
  EXPECT_LT(variation(smooth), 0.5 * variation(flat));  // measured 0.13
  EXPECT_NEAR(mean(smooth.rgb, 1), mean(flat.rgb, 1), 0.03 * mean(flat.rgb, 1));
}

namespace {

// An emitter (L0 = 1, black) filling the view below a horizontal edge that crosses pixel
// row 8 of a 16-row image at 0.3 of the row's height: that row's pixels are covered 0.7,
// the rows above 0 and the rows below 1. A 90-degree pinhole at the origin looks down -z;
// at z = -1 the image row y (row 0 at the top) is at height 1 - 2 y / 16.
struct EdgeScene {
  static sc::SceneDescription lamp() {
    const double edge = 1 - 2 * 8.3 / 16;
    sc::SceneDescription d;
    d.vertices = {{-20, -3, -1}, {20, -3, -1}, {20, edge, -1}, {-20, edge, -1}};
    d.triangles = {{0, 1, 2}, {0, 2, 3}};
    d.materials = {{"lamp", sc::MaterialKind::Diffuse, {0, 0, 0}, {1, 1, 1}}};
    d.triangle_material = {0, 0};
    return d;
  }
  sc::Scene s{lamp()};
  sv::Solution none;
  EdgeScene() {
    none.emitted.assign(2, {});
    none.reflected.assign(2, {});
    none.reflected_back.assign(2, {});
  }
  std::vector<double> row(const sc::RayCaster& caster, sv::RenderOptions o, std::uint32_t y = 8) const {
    o.height = 16;
    o.gather = 0;
    o.direct = o.indirect = false;
    const auto img = sv::render(s, caster, none, camera({0, 0, 0}, {0, 0, -1}, 90, 16), o);
    std::vector<double> out;
    for (std::uint32_t x = 0; x < o.width; ++x) out.push_back(img.rgb[3 * (std::size_t{y} * o.width + x) + 1]);
    return out;
  }
};

}  // namespace

TEST(Render, PixelSamplesDecorrelateAnEdgeAcrossARow) {
  const EdgeScene e;
  const sc::RayCaster caster(e.s);
  // The paper's Halton points, the same in every pixel: at spp 4 their heights are 0, 1/3,
  // 2/3, 1/9, two of them below the edge: the whole row at 0.5, a band 0.2 off.
  for (double v : e.row(caster, {.width = 64, .spp = 4, .pixel_samples = sv::PixelSamples::Halton})) EXPECT_NEAR(v, 0.5, 1e-6);
  // Owen-scrambled Sobol per pixel: one sample in each quarter of the pixel's height, the
  // one in [0.25, 0.5) below the edge with probability 0.8, so a pixel is 0.5 or 0.75
  // (mean 0.7, standard deviation 0.25 x 0.4 = 0.1). The row of 256 pixels: 0.7 within
  // 0.02 (3.2 standard deviations of its mean, 0.00625).
  const auto sobol = e.row(caster, {.width = 256, .spp = 4, .threads = 2});
  double m = 0;
  for (double v : sobol) {
    EXPECT_TRUE(std::abs(v - 0.5) < 1e-6 || std::abs(v - 0.75) < 1e-6) << v;
    m += v / static_cast<double>(sobol.size());
  }
  EXPECT_NEAR(m, 0.7, 0.02);
  // 16 samples: one in each sixteenth of the height, so 11 or 12 of them below the edge.
  for (double v : e.row(caster, {.width = 64, .spp = 16, .threads = 2}))
    EXPECT_TRUE(std::abs(v - 11.0 / 16) < 1e-6 || std::abs(v - 12.0 / 16) < 1e-6) << v;
  // The rows that the edge does not cross are exact either way.
  for (double v : e.row(caster, {.width = 64, .spp = 4}, 7)) EXPECT_EQ(v, 0.0);
  for (double v : e.row(caster, {.width = 64, .spp = 4}, 9)) EXPECT_EQ(v, 1.0);
}

TEST(Render, PixelSamplesAreUnbiasedInEveryPixel) {
  // Each pixel's expected coverage over seeds is the true 0.7: 256 seeds of an 8-pixel row
  // at spp 4 (standard deviation 0.1 a render): every pixel within 0.025 (4 standard
  // deviations of a 256-seed mean), where the Halton pattern would be 0.2 off in all.
  const EdgeScene e;
  const sc::RayCaster caster(e.s);
  std::vector<double> sum(8, 0.0);
  for (std::uint64_t seed = 0; seed < 256; ++seed) {
    const auto r = e.row(caster, {.width = 8, .spp = 4, .seed = seed});
    for (std::size_t x = 0; x < 8; ++x) sum[x] += r[x] / 256;
  }
  for (double v : sum) EXPECT_NEAR(v, 0.7, 0.025);
}
