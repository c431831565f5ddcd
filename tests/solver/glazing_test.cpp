// Glass (scene::MaterialKind::Glass, a thin pane) in both passes: light through a pane
// is the light times the pane's transmittance at its angle (scene::pane), and what a pane
// does not transmit it reflects or absorbs, in the particles' exact tallies and in what
// the gather pass's rays carry.

#include <cmath>
#include <cstdint>
#include <numbers>
#include <numeric>
#include <random>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "qmcrad/scene/ray_caster.hpp"
#include "qmcrad/scene/sky.hpp"
#include "qmcrad/scene/surface.hpp"
#include "qmcrad/solver/render.hpp"

#include "../../libsolver/src/emitters/emitters.hpp"  // internal: the emitter interface
#include "helpers.hpp"
#include "scene_builders.hpp"

namespace sc = qmcrad::scene;
namespace sv = qmcrad::solver;
namespace qmc = qmcrad::qmc;
using std::numbers::pi;

namespace {

constexpr double kTn = 0.8;  // the panes' normal transmittance

// Adds a horizontal square pane [-h, h]^2 at height z (two triangles, facing +z) to d.
void add_pane(sc::SceneDescription& d, double h, double z, sc::Color tn = {kTn, kTn, kTn}) {
  const auto base = static_cast<std::uint32_t>(d.vertices.size());
  d.vertices.insert(d.vertices.end(), {{-h, -h, z}, {h, -h, z}, {h, h, z}, {-h, h, z}});
  d.triangles.push_back({base, base + 1, base + 2});
  d.triangles.push_back({base, base + 2, base + 3});
  sc::Material glass{"glass", sc::MaterialKind::Glass, {}, {}};
  glass.transmittance = tn;
  d.materials.push_back(glass);
  const auto m = static_cast<std::uint32_t>(d.materials.size() - 1);
  d.triangle_material.push_back(m);
  d.triangle_material.push_back(m);
}

sc::Light parallel(double theta, double e) {
  sc::Light l;
  l.kind = sc::Light::Kind::Directional;
  l.name = "sun";
  l.direction = {std::sin(theta), 0, -std::cos(theta)};
  l.irradiance = {e, e, e};
  return l;
}

std::vector<sv::PointIrradiance> at_points(const sc::Scene& s, const sv::Solution& sol, const std::vector<sc::Vec3>& xs,
                                           std::uint32_t spp = 4) {
  const sc::RayCaster caster(s);
  std::vector<sv::IrradiancePoint> pts;
  for (const sc::Vec3& x : xs) pts.push_back({x, {0, 0, 1}});
  sv::RenderOptions o;
  o.spp = spp;
  o.threads = 2;
  return sv::irradiance_at(s, caster, sol, pts, o);
}

}  // namespace

// A parallel light at 35 degrees through a pane above a black floor. The gather pass's
// shadow ray crosses the pane: E cos(theta) T(cos theta) at every point, but for the
// shadow ray's origin, moved the ray caster's epsilon off the floor: its direction to the
// far target tilts by epsilon over the distance (below 1e-6), and T with it (measured
// 4e-8): 1e-6. The particles: each reaching the pane is reflected with probability
// max R, transmitted with max T (the walk's next direction coordinate), absorbed
// otherwise, and what it carries on is weighted so that the floor gets T of it; its
// triangles' irradiance is the births' and the choices' quadrature, measured within
// 0.4% at 2^18 paths: 1%. Nothing is lost: emitted = absorbed + escaped to the last bit.
TEST(Glazing, ParallelLightThroughAPaneIsTransmittedAtItsAngle) {
  sc::SceneDescription d = qmcrad::test::floor_scene(2, 2, 0);
  add_pane(d, 4, 1);
  const double theta = 35 * pi / 180;
  d.light_sources = {parallel(theta, 100)};
  const sc::Scene s(std::move(d));
  const double T = sc::pane(s.materials()[1], std::cos(theta)).transmitted.r;
  const sv::Solution sol = qmcrad::test::solve(s, qmc::SequenceKind::Sobol, 1 << 18, 4, 2, sv::Termination::Truncated);
  const std::vector<sc::Vec3> xs = {{0.1, 0.2, 0}, {-1.5, 1.2, 0}, {1.7, -1.9, 0}};
  const std::vector<sv::PointIrradiance> e = at_points(s, sol, xs);
  for (std::size_t i = 0; i < xs.size(); ++i) EXPECT_NEAR(e[i].direct.r / (100 * std::cos(theta) * T), 1, 1e-6) << i;
  for (std::uint32_t t = 0; t < 8; ++t)  // the floor's triangles
    EXPECT_NEAR(sv::incoming_power(sol, t, 0) / s.area()[t] / (100 * std::cos(theta) * T), 1, 0.01) << t;
  const sv::Tallies& tl = sol.tallies;
  for (std::size_t c = 0; c < 3; ++c) EXPECT_TRUE(tl.emitted[c] == tl.absorbed[c] + tl.escaped[c] + tl.truncated[c]) << c;
}

// Energy at a pane, particle by particle, in the tallies: a parallel light falls on a
// large pane, with nothing else but a speck of floor far below. The births are uniform on
// the bounding sphere's disc (radius R, across the light), of which the pane's shadow, a
// 2h x 2h cos(theta) rectangle, takes f = 4 h^2 cos(theta) / (pi R^2); the rest escapes.
// What reaches the pane it reflects (up), transmits (down) or absorbs: absorbed / emitted
// = f (1 - R - T) and escaped / emitted = 1 - f (1 - R - T), each within the births' and
// choices' quadrature (2^16 paths: measured 2e-4; 2e-3), for light through either side.
TEST(Glazing, APaneReflectsTransmitsAndAbsorbsWhatArrives) {
  for (const bool from_below : {false, true}) {
    sc::SceneDescription d = qmcrad::test::floor_scene(0.01, 1, 0);
    for (sc::Vec3& v : d.vertices) v = v + sc::Vec3{0, 0, -50};  // far below: nothing reaches it
    add_pane(d, 400, 0, {0.7, 0.5, 0.3});
    const double theta = 50 * pi / 180;
    sc::Light l = parallel(theta, 10);
    if (from_below) l.direction.z = -l.direction.z;
    d.light_sources = {l};
    const sc::Scene s(std::move(d));
    const sc::PaneWeights w = sc::pane(s.materials()[1], std::cos(theta));
    const sv::Solution sol = qmcrad::test::solve(s, qmc::SequenceKind::Sobol, 1 << 16, 4, 2, sv::Termination::Truncated);
    const sv::Tallies& tl = sol.tallies;
    const double R[3] = {w.reflected.r, w.reflected.g, w.reflected.b}, T[3] = {w.transmitted.r, w.transmitted.g, w.transmitted.b};
    const double radius = 0.5 * s.bounds().diagonal(), f = 4 * 400.0 * 400.0 * std::cos(theta) / (pi * radius * radius);
    for (std::size_t c = 0; c < 3; ++c) {
      const double emitted = static_cast<double>(tl.emitted[c]), lost = f * (1 - R[c] - T[c]);
      EXPECT_NEAR(static_cast<double>(tl.escaped[c]) / emitted, 1 - lost, 2e-3) << c << " " << from_below;
      EXPECT_NEAR(static_cast<double>(tl.absorbed[c]) / emitted, lost, 2e-3) << c << " " << from_below;
      EXPECT_TRUE(tl.emitted[c] == tl.absorbed[c] + tl.escaped[c] + tl.truncated[c]) << c;
    }
  }
}

// The eye at a pane follows its transmission and adds its reflection at once. A camera
// between an emitting floor (radiance 5, reflectance 0) and a pane looks up at a uniform
// sky: each sample is L T(mu) + 5 R(mu) exactly, with no choice and so no noise; the
// image's mean differs from that at the pixels' centres only by T's and R's curvature
// across a pixel (measured 5e-6): 5e-5. Without the pane's reflection the mean would be
// 2% low.
TEST(Glazing, EyeRaysSeeThroughAPaneAndItsReflection) {
  sc::SceneDescription d = qmcrad::test::floor_scene(400, 1, 0);
  for (sc::Vec3& v : d.vertices) v = v + sc::Vec3{0, 0, -1};
  d.materials[0].emission = {5, 5, 5};
  add_pane(d, 400, 1);
  d.light_sources = {qmcrad::test::sky(sc::Light::SkyModel::Uniform, 100)};
  const sc::Scene s(std::move(d));
  const sv::Solution sol = qmcrad::test::solve(s, qmc::SequenceKind::Sobol, 1 << 10, 2, 2, sv::Termination::Truncated);
  const sc::RayCaster caster(s);
  const sc::Camera cam = qmcrad::test::looking_up({0, 0, 0}, 90, 64);
  sv::RenderOptions o;
  o.spp = 16;
  o.threads = 2;
  const sv::RenderedImage img = sv::render(s, caster, sol, cam, o);
  double mean = 0, exact = 0;
  for (std::uint32_t y = 0; y < cam.height; ++y)
    for (std::uint32_t x = 0; x < cam.width; ++x) {
      mean += static_cast<double>(img.rgb[3 * (y * cam.width + x)]);
      const double px = (2 * (x + 0.5) / cam.width - 1), py = (1 - 2 * (y + 0.5) / cam.height);
      const sc::PaneWeights w = sc::pane(s.materials()[1], 1 / std::sqrt(1 + px * px + py * py));
      exact += 100 / pi * w.transmitted.r + 5 * w.reflected.r;
    }
  EXPECT_NEAR(mean / exact, 1, 5e-5);
}

namespace {

using qmcrad::test::black_room;
using qmcrad::test::in_opening;
using qmcrad::test::kRoof;
using qmcrad::test::kWindow;
using qmcrad::test::Opening;

// The sky component at x (normal +z) through opening o, in lx: the integral over the
// opening's area of L(w) cos(x) cos(opening) / r^2, times the pane's T at the opening's
// cosine when glazed, by a composite Gauss-Legendre rule (50 x 50 panels of 4 x 4 points:
// for a smooth integrand on a rectangle, error far below 1e-9 of it).
double sky_component(const sc::Light& sky, const sc::Material* pane, const Opening& o, sc::Vec3 x, sc::Vec3 n = {0, 0, 1}) {
  static const double g[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563, 0.8611363115940526};
  static const double gw[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461, 0.3478548451374538};
  const int panels = 50;
  const sc::Vec3 m = sv::detail::normalized(sc::cross(o.u, o.v));
  const double area = sc::length(sc::cross(o.u, o.v));
  double sum = 0;
  for (int pi_ = 0; pi_ < panels; ++pi_)
    for (int pj = 0; pj < panels; ++pj)
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
          const double a = (pi_ + 0.5 + 0.5 * g[i]) / panels, b = (pj + 0.5 + 0.5 * g[j]) / panels;
          const sc::Vec3 p = o.corner + a * o.u + b * o.v;
          const sc::Vec3 d = p - x;
          const double r2 = sc::dot(d, d), r = std::sqrt(r2);
          const sc::Vec3 w = (1 / r) * d;
          const double cx = sc::dot(w, n), co = std::abs(sc::dot(w, m));
          if (!(cx > 0) || w.z == 0) continue;
          double f = sc::sky_radiance(sky, w).r * cx * co / r2;
          if (pane) f *= sc::pane(*pane, co).transmitted.r;
          sum += f * gw[i] * gw[j] / 4;
        }
  return sum * area / (panels * panels);
}

// The room with its glazed window (a portal when asked), walls grey (0.5), under a sky of
// model and 10 klx with a ground of 0.2.
sc::Scene grey_room(sc::Light::SkyModel model, bool portals) {
  sc::SceneDescription d = black_room(false, true, true, portals);
  d.materials[0].reflectance = {0.5, 0.5, 0.5};
  sc::Light sky = qmcrad::test::sky(model, 10000);
  sky.ground = (0.2 * 10000 / pi) * sc::Color{1, 1, 1};
  d.light_sources = {sky};
  return sc::Scene(std::move(d));
}

std::vector<sv::PointIrradiance> defaults_at(const sc::Scene& s, const std::vector<sc::Vec3>& xs, sc::Vec3 n = {0, 0, 1},
                                             std::uint64_t paths = 1 << 10) {
  const sc::RayCaster caster(s);
  const sv::Solution sol = qmcrad::test::solve(s, qmc::SequenceKind::Sobol, paths, 2, 2, sv::Termination::Truncated);
  std::vector<sv::IrradiancePoint> pts;
  for (const sc::Vec3& x : xs) pts.push_back({x, n});
  sv::RenderOptions o;  // the defaults of --points: 4 samples a point
  o.threads = 2;
  return sv::irradiance_at(s, caster, sol, pts, o);
}

}  // namespace

// The daylight factor of a black room's work plane under its roof opening and behind its
// window, open and glazed, at the defaults of --points (4 samples a point), against the
// sky component's integral over the opening. With the openings as portals each point's
// light samples each take 128 directions over the openings (kPortalSamplesAtPoints), an
// Owen-scrambled net uniform in solid angle, warped towards the cosine: the estimate
// varies with L(w) cos over each opening only. Measured within 0.15% (uniform and
// overcast skies, 8 points, roof and window, open and glazed; 0.7% at 64 directions, 1.7%
// at 16, 0.035% at 256, 5e-5 at 4096: no bias); 1% is the floor. (Without portals
// the defaults give 0 below the roof opening: no cosine sample passes it.)
TEST(Glazing, ADaylightFactorThroughAnOpeningIsItsSkyComponentAtTheDefaults) {
  const std::vector<sc::Vec3> xs = {{0, 0, 0.75},      {0.4, -0.3, 0.75}, {1.5, 0.2, 0.75},   {-1.2, 1.4, 0.75},
                                    {1.9, -0.6, 0.85}, {0.5, 0.7, 0.1},   {-1.8, -1.8, 0.75}, {1.0, 0.0, 2.0}};
  for (const auto model : {sc::Light::SkyModel::Uniform, sc::Light::SkyModel::Overcast})
    for (const bool glazed : {false, true}) {
      sc::SceneDescription d = black_room(true, true, glazed, true);
      d.light_sources = {qmcrad::test::sky(model, 10000)};
      const sc::Scene s(std::move(d));
      const sc::Material* pane = glazed ? &s.materials()[1] : nullptr;
      const std::vector<sv::PointIrradiance> e = defaults_at(s, xs);
      for (std::size_t i = 0; i < xs.size(); ++i) {
        const double exact =
            sky_component(s.light_sources()[0], pane, kRoof, xs[i]) + sky_component(s.light_sources()[0], pane, kWindow, xs[i]);
        ASSERT_GT(exact, 0);
        EXPECT_NEAR(e[i].direct.r / exact, 1, 0.01)
            << (model == sc::Light::SkyModel::Uniform ? "uniform" : "overcast") << (glazed ? " glazed" : " open") << " point "
            << i << ": DF " << 100 * e[i].direct.r / 10000 << "% against " << 100 * exact / 10000 << "%";
      }
    }
}

// The two samples of a sky with portals, its own (leaving out the directions through a
// portal) and the portals' (leaving out those through an earlier portal), average to its
// unoccluded contribution, whatever the portals: two overlapping ones, one edge-on, one
// behind the point, for normals up, tilted and sideways, the ground's too. 2^17
// pseudo-random samples: measured within 0.33% (0.81% at 2^15: the noise of samples near
// a large portal close by); 1% (a density off by a portal's share, or a direction counted
// twice, is 5% off or more).
TEST(Glazing, PortalsSplitTheSkyWithoutBias) {
  sc::SceneDescription d = qmcrad::test::floor_scene(3, 1, 0);
  sc::Light l = qmcrad::test::sky(sc::Light::SkyModel::Overcast, 100);
  l.ground = {20, 20, 20};
  d.light_sources = {l};
  d.portals = {{"a", {-1, -1, 2}, {2, 0, 0}, {0, 1.5, 0}, ""},
               {"b", {-0.5, -0.5, 3}, {2, 0, 0}, {0, 2, 0}, ""},  // behind a, partly
               {"c", {2, -1, 0.5}, {0, 2, 0}, {0, 0, 1}, ""},     // a window to the side
               {"d", {-1, -1, 1}, {2, 0, 0}, {0, 0, 1}, ""},      // edge-on from (0, -1, 1)
               {"e", {-1, -1, -2}, {2, 0, 0}, {0, 2, 0}, ""}};    // below
  const sc::Scene s(std::move(d));
  const sv::detail::Emitters e(s);
  ASSERT_TRUE(e.samples_portals(0) && e.samples_portals(1));
  const sc::Vec3 x{0, -1, 1};
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u01(0, 1);
  for (const sc::Vec3 n : {sc::Vec3{0, 0, 1}, sv::detail::normalized({1, 0.3, 1}), sc::Vec3{1, 0, 0}, sc::Vec3{0, 0, -1}})
    for (std::size_t k = 0; k < 2; ++k) {
      const double exact = e.unoccluded(k, x, n);
      if (!(exact > 1e-9)) continue;  // the sky seen facing down: nothing, to rounding
      const sv::detail::EmitterView v = e.view(k, x, n);
      const int samples = 1 << 17;
      double sum = 0;
      for (int i = 0; i < samples; ++i) {
        const double u1 = u01(rng), u2 = u01(rng);
        for (const sv::detail::Incident& in : {e.incident(v, x, u1, u2, 1e-9), e.through_portals(v, x, u1, u2)})
          if (in.valid && sc::dot(n, in.direction) > 0) sum += sc::dot(n, in.direction) * in.radiance.sum() * in.inv_pdf;
      }
      EXPECT_NEAR(sum / samples / exact, 1, 0.01) << k << " " << n.x << " " << n.y << " " << n.z;
    }
}

// The daylight factor's parts at points facing the window of a grey room under an
// overcast sky with a ground: the sky seen directly and the ground seen directly, each its
// quadrature over the opening's directions above and below the horizon (sky_radiance gives
// the ground's radiance below it) within 1% at the defaults, as above; their sum is the
// direct light to rounding, and the walls' interreflection comes on top (indirect > 0).
TEST(Glazing, TheDaylightFactorSplitsIntoTheSkysTheGroundsAndTheReflectedLight) {
  const sc::Scene s = grey_room(sc::Light::SkyModel::Overcast, true);
  const std::vector<sc::Vec3> xs = {{1.0, 0.0, 1.6}, {0.2, 0.5, 1.2}, {1.5, -0.3, 2.0}};
  const sc::Vec3 n{1, 0, 0};  // facing the window
  const std::vector<sv::PointIrradiance> e = defaults_at(s, xs, n, 1 << 16);
  for (std::size_t i = 0; i < xs.size(); ++i) {
    // The quadrature of sky_radiance over the opening: the sky above the horizon, the ground below.
    const double both = sky_component(s.light_sources()[0], &s.materials()[1], kWindow, xs[i], n);
    sc::Light only_sky = s.light_sources()[0];
    only_sky.ground = {};
    const double sky_part = sky_component(only_sky, &s.materials()[1], kWindow, xs[i], n);
    EXPECT_NEAR(e[i].sky.r / sky_part, 1, 0.01) << i;
    EXPECT_NEAR(e[i].ground.r / (both - sky_part), 1, 0.01) << i;
    EXPECT_NEAR(e[i].sky.r + e[i].ground.r, e[i].direct.r, 1e-9 * e[i].direct.r) << i;
    EXPECT_GT(e[i].indirect.r, 0) << i;
  }
}

namespace {

// The grey room (grey_room's walls and window, a portal when asked) lit by lights alone:
// each diffuse cell's incoming power from a pass of paths (Owen-scrambled, seed).
std::vector<double> lit_cells(const std::vector<sc::Light>& lights, bool portals, std::uint64_t paths, std::uint64_t seed) {
  sc::SceneDescription d = black_room(false, true, true, portals);
  d.materials[0].reflectance = {0.5, 0.5, 0.5};
  d.light_sources = lights;
  const sc::Scene s(std::move(d));
  const sv::Solution sol = qmcrad::test::solve(s, qmc::SequenceKind::SobolOwen, paths, 8, 2, sv::Termination::Truncated, seed);
  std::vector<double> cells;
  for (std::uint32_t t = 0; t < s.triangle_count(); ++t)
    if (s.material_of(t).diffuse()) cells.push_back(sv::incoming_power(sol, t, 0));
  return cells;
}

// Births aimed at the portals keep the light and lower its noise: the room's total at 2^18
// paths with portals against 2^22 without (within 1.5%), and two seeds' cell-by-cell RMS
// difference at 2^15 paths, with portals below 0.7 of it without.
void expect_aimed_births_help(const std::vector<sc::Light>& lights) {
  const auto total = [](const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0); };
  const auto rms = [](const std::vector<double>& a, const std::vector<double>& b) {
    double e = 0, r = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      e += (a[i] - b[i]) * (a[i] - b[i]);
      r += 0.25 * (a[i] + b[i]) * (a[i] + b[i]);
    }
    return std::sqrt(e / r);
  };
  const double reference = total(lit_cells(lights, false, 1 << 22, 1)), aimed = total(lit_cells(lights, true, 1 << 18, 1));
  const double noise_aimed = rms(lit_cells(lights, true, 1 << 15, 2), lit_cells(lights, true, 1 << 15, 3));
  const double noise_plain = rms(lit_cells(lights, false, 1 << 15, 2), lit_cells(lights, false, 1 << 15, 3));
  EXPECT_NEAR(aimed / reference, 1, 0.015);
  EXPECT_LT(noise_aimed, 0.7 * noise_plain);
}

}  // namespace

// The sky's particles aimed at the portals (Emitters::aimed): a grey room lit through its
// glazed window under a uniform sky and its ground. Without portals a birth over the
// bounding disc reaches the room through the window only rarely (most meet the outside
// walls); with them half of the births are lines through the window, weighted by the
// disc's density over the mixture's. The same light in expectation: the room's total at
// 2^18 paths with portals within 1.5% of 2^22 paths without (measured 0.27%; the
// reference's own noise is about 0.5%). And less noise: two seeds of 2^15 paths differ
// cell by cell (1400 cells) by RMS 79% with portals, 138% without (measured; a ratio of
// 0.57, the cells' variance about a third): below 0.7.
TEST(Glazing, SkyParticlesAimedThroughThePortalsKeepTheRoomsLight) {
  sc::Light sky = qmcrad::test::sky(sc::Light::SkyModel::Uniform, 10000);
  sky.ground = (0.2 * 10000 / pi) * sc::Color{1, 1, 1};
  expect_aimed_births_help({sky});
}

// The sun's particles aimed at the portals too (Emitters::aimed): the grey room lit by a
// sun alone, 31 degrees high in front of its window (no sky). Its beam fills the bounding
// disc and the window takes a small part of it: without portals about 5% of the births
// enter (the window's 1.6 m^2 across the beam of the disc's 32), with them besides half of
// the births are lines through the window. The same light in expectation: 2^18 paths with
// portals within 1.5% of 2^22 without (measured 0.11%); less noise: two seeds of 2^15
// paths differ cell by cell by RMS 12.9% with portals, 30.1% without (measured: 0.43 of
// it): below 0.7.
TEST(Glazing, SunParticlesAimedThroughThePortalsKeepTheRoomsLight) {
  sc::Light sun;
  sun.kind = sc::Light::Kind::Sun;
  sun.name = "sun";
  sun.direction = -1.0 * sv::detail::normalized({1, 0.2, 0.6});
  sun.irradiance = {100, 100, 100};
  expect_aimed_births_help({sun});
}
