// Glass (scene::MaterialKind::Glass, a thin pane) in both passes: light through a pane
// is the light times the pane's transmittance at its angle (scene::pane), and what a pane
// does not transmit it reflects or absorbs, in the particles' exact tallies and in what
// the gather pass's rays carry.

#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "qmcrad/scene/ray_caster.hpp"
#include "qmcrad/scene/surface.hpp"
#include "qmcrad/solver/render.hpp"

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

// The gather pass's rays at a pane choose its reflection or its transmission by their
// mean weights, each carrying its weight over its probability: in the mean the pane's R
// and T. A camera under a pane looks up at a uniform sky: each pixel is L T(mu) (the
// reflection looks down, at nothing). Over 64 x 64 pixels of 16 samples each the mean is
// within its standard error of the exact mean (a sample is L T / p_T with probability p_T
// = 0.92, else 0: a spread of 0.3 of the mean, 0.12% over 65536 samples; measured 0.12%
// off): 0.5% is 4 of them, and a choice that forgot its weight is 8% off. The pane is two
// triangles: rays through their shared edge cross it (a pane is two-sided, which the ray
// caster's edge rule for one-sided faces must know: it once lost them, 0.5% here).
TEST(Glazing, EyeRaysSeeThroughAPaneAttenuated) {
  sc::SceneDescription d = qmcrad::test::floor_scene(0.01, 1, 0);
  for (sc::Vec3& v : d.vertices) v = v + sc::Vec3{0, 0, -50};
  add_pane(d, 400, 1);
  d.light_sources = {qmcrad::test::sky(sc::Light::SkyModel::Uniform, 100)};
  const sc::Scene s(std::move(d));
  const sv::Solution sol = qmcrad::test::solve(s, qmc::SequenceKind::Sobol, 1 << 10, 2, 2, sv::Termination::Truncated);
  const sc::RayCaster caster(s);
  sc::Camera cam;
  cam.eye = {0, 0, 0};
  cam.look_at = {0, 0, 1};
  cam.up = {0, 1, 0};
  cam.fov_y = 90;
  cam.width = cam.height = 64;
  sv::RenderOptions o;
  o.spp = 16;
  o.threads = 2;
  const sv::RenderedImage img = sv::render(s, caster, sol, cam, o);
  double mean = 0, exact = 0;
  for (std::uint32_t y = 0; y < cam.height; ++y)
    for (std::uint32_t x = 0; x < cam.width; ++x) {
      mean += static_cast<double>(img.rgb[3 * (y * cam.width + x)]);
      // The pixel's centre ray (the 16 samples spread over it: T varies by 1e-3 across one).
      const double px = (2 * (x + 0.5) / cam.width - 1), py = (1 - 2 * (y + 0.5) / cam.height);
      const double mu = 1 / std::sqrt(1 + px * px + py * py);
      exact += 100 / pi * sc::pane(s.materials()[1], mu).transmitted.r;
    }
  EXPECT_NEAR(mean / exact, 1, 0.005);
}
