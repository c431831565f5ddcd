// Light sources (scene::Light: point, spot, directional) in both passes, against analytic
// answers: the gather pass's irradiance at points is the inverse-square law exactly; the
// particle pass's tallies are the light's flux through each triangle, and a closed room
// holds the light's exact flux, reflected as the series says.

#include <array>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "qmcrad/scene/photometric.hpp"
#include "qmcrad/scene/ray_caster.hpp"
#include "qmcrad/scene/sky.hpp"
#include "qmcrad/solver/render.hpp"

#include "../../libsolver/src/emitters/emitters.hpp"  // internal: the emitter interface
#include "../../libsolver/src/light_choice.hpp"       // internal: the light rules
#include "emitter_helpers.hpp"
#include "helpers.hpp"
#include "scene_builders.hpp"

namespace sc = qmcrad::scene;
namespace sv = qmcrad::solver;
namespace qmc = qmcrad::qmc;
using qmcrad::test::closed_room;
using qmcrad::test::floor_scene;
using qmcrad::test::sky;
using std::numbers::pi;

namespace {

sc::Light point(sc::Vec3 p, sc::Color intensity) {
  sc::Light l;
  l.kind = sc::Light::Kind::Point;
  l.name = "lamp";
  l.position = p;
  l.intensity = intensity;
  return l;
}

sc::Light spot(sc::Vec3 p, sc::Vec3 axis, double inner_deg, double outer_deg, sc::Color intensity) {
  sc::Light l = point(p, intensity);
  l.kind = sc::Light::Kind::Spot;
  l.direction = axis;
  l.inner_cone = inner_deg * pi / 180;
  l.outer_cone = outer_deg * pi / 180;
  return l;
}

// A luminaire of a fixture file at p, its nadir down (-z), C = 0 along +x, 1 W/sr per cd.
sc::Light luminaire(sc::Vec3 p, const std::string& file) {
  sc::Light l;
  l.kind = sc::Light::Kind::Goniometric;
  l.name = file;
  l.position = p;
  l.direction = {0, 0, -1};
  l.c0 = {1, 0, 0};
  l.intensity = {1, 1, 1};
  l.table = std::make_shared<const sc::PhotometricTable>(
      sc::read_photometric(std::string(QMCRAD_SCENE_FIXTURES) + "photometric/files/" + file));
  return l;
}

// The documented orientation, computed apart from the solver, for a luminaire as
// luminaire() places it (nadir or aim -z, c0 +x, so X90 = +y). Type C: gamma from the
// nadir, C anticlockwise from +x seen from above (towards +y), in degrees. Types B and A
// (the fixtures type_b*.ies, type_a*.ies, whose candela make_photometric.py writes as
// f(H, V) = 1000 + 4 H + 2 V + 0.03 H V, or f(|H|, V)): V towards c0, H towards -X90; B's
// planes about X90 (V their tilt, H the latitude), A's about c0 (H the azimuth, V the
// latitude). The value is the formula's, not the table's.
double candela_from(const sc::Light& l, sc::Vec3 x) {
  const sc::Vec3 v = x - l.position, e = (1 / sc::length(v)) * v;
  const auto system = l.table->system;
  if (system == sc::PhotometricTable::System::C) {
    const double gamma = std::acos(-e.z) * 180 / pi;
    double c = std::atan2(e.y, e.x) * 180 / pi;
    if (c < 0) c += 360;
    return l.table->candela_at(c, gamma);
  }
  const bool b = system == sc::PhotometricTable::System::B;
  const double V = (b ? std::atan2(e.x, -e.z) : std::asin(e.x)) * 180 / pi;
  double H = (b ? std::asin(-e.y) : std::atan2(-e.y, -e.z)) * 180 / pi;
  if (l.table->source.find("symmetric") != std::string::npos) H = std::abs(H);
  return 1000 + 4 * H + 2 * V + 0.03 * H * V;
}

// The luminaires the two passes are checked with: types C, B, A, and B laterally symmetric.
const char* const kLuminaires[] = {"full.ies", "type_b.ies", "type_a.ies", "type_b_symmetric.ies"};

// The solid angle of triangle (A, B, C) seen from x (Van Oosterom and Strackee 1983).
double solid_angle(sc::Vec3 x, sc::Vec3 A, sc::Vec3 B, sc::Vec3 C) {
  const sc::Vec3 a = A - x, b = B - x, c = C - x;
  const double la = sc::length(a), lb = sc::length(b), lc = sc::length(c);
  const double num = std::abs(sc::dot(a, sc::cross(b, c)));
  const double den = la * lb * lc + sc::dot(a, b) * lc + sc::dot(a, c) * lb + sc::dot(b, c) * la;
  return 2 * std::atan2(num, den);
}

sv::Solution trace(const sc::Scene& s, std::uint64_t paths, std::uint32_t bounces, sv::Termination t) {
  return qmcrad::test::solve(s, qmc::SequenceKind::Sobol, paths, bounces, 2, t);
}

// The irradiance at points facing +z, spp samples of light_samples each.
std::vector<sv::PointIrradiance> at_floor_points(const sc::Scene& s, const sv::Solution& sol, const std::vector<sc::Vec3>& xs,
                                                 std::uint32_t spp = 1, std::uint32_t light_samples = 1) {
  const sc::RayCaster caster(s);
  std::vector<sv::IrradiancePoint> pts;
  for (const sc::Vec3& x : xs) pts.push_back({x, {0, 0, 1}});
  sv::RenderOptions o;
  o.spp = spp;
  o.light_samples = light_samples;
  o.threads = 2;
  return sv::irradiance_at(s, caster, sol, pts, o);
}

std::vector<sc::Vec3> floor_points(double h, int n) {
  std::vector<sc::Vec3> xs;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) xs.push_back({-h + 2 * h * (i + 0.37) / n, -h + 2 * h * (j + 0.61) / n, 0});
  return xs;
}

}  // namespace

// The gather pass evaluates a delta light by one shadow ray, without noise: E = I h / d^3
// at every point of a black floor, to rounding. (The floor is 1e-3; a delta light's
// estimate is one product of doubles, so 1e-12 leaves room only for the rounding of d^3.)
TEST(Lights, APointLightGivesTheInverseSquareLawAtEveryPoint) {
  sc::SceneDescription s_d = floor_scene(5, 4, 0);
  const sc::Vec3 p{0.3, -0.2, 2};
  s_d.light_sources = {point(p, {1, 2, 3})};
  sc::Scene s(std::move(s_d));
  const sv::Solution sol = trace(s, 1 << 12, 4, sv::Termination::Truncated);
  const std::vector<sc::Vec3> xs = floor_points(5, 9);
  const std::vector<sv::PointIrradiance> e = at_floor_points(s, sol, xs);
  for (std::size_t i = 0; i < xs.size(); ++i) {
    const double d = sc::length(p - xs[i]), exact = p.z / (d * d * d);
    EXPECT_NEAR(e[i].direct.r / exact, 1, 1e-12) << i;
    EXPECT_NEAR(e[i].direct.b / exact, 3, 3e-12) << i;
    EXPECT_EQ(e[i].indirect.sum(), 0) << i;  // a black floor reflects nothing
  }
}

// The particle pass births a point light's particles uniformly over the sphere: each
// floor triangle receives I times the solid angle it subtends, the flux through it.
TEST(Lights, APointLightsParticlesBringEachTriangleItsSolidAngle) {
  sc::SceneDescription s_d = floor_scene(2, 2, 0);
  const sc::Vec3 p{0.25, 0.1, 1};
  s_d.light_sources = {point(p, {2, 2, 2})};
  sc::Scene s(std::move(s_d));
  const std::uint64_t paths = 1 << 18;
  const sv::Solution sol = trace(s, paths, 4, sv::Termination::Truncated);
  EXPECT_DOUBLE_EQ(sol.total_power.r, 4 * pi * 2);  // Phi = 4 pi I
  for (std::uint32_t t = 0; t < s.triangle_count(); ++t) {
    const double exact = 2 * solid_angle(p, s.vertex(t, 0), s.vertex(t, 1), s.vertex(t, 2));
    // Each triangle takes 3-12% of the paths, whose direction coordinates (a 2-D Sobol
    // projection) meet its curved preimage with an error measured at most 0.3% at 2^18
    // paths (and 3e-4 at 2^22: the QMC rate, about N^-0.85). 1% is outside that, and far
    // inside a wrong distribution's error (a cosine lobe instead of the sphere: 30%).
    EXPECT_NEAR(sv::incoming_power(sol, t, 0) / exact, 1, 0.01) << t;
  }
}

// A spot is full inside its inner cone and zero outside its outer one, the squared ramp
// in cos between; its flux is I times its falloff's solid angle.
TEST(Lights, ASpotIsFullInsideItsInnerConeAndDarkOutsideItsOuterOne) {
  sc::SceneDescription s_d = floor_scene(5, 4, 0);
  const sc::Vec3 p{0, 0, 2};
  s_d.light_sources = {spot(p, {0, 0, -1}, 20, 40, {1, 1, 1})};
  sc::Scene s(std::move(s_d));
  const sv::Solution sol = trace(s, 1 << 12, 4, sv::Termination::Truncated);
  const std::vector<sc::Vec3> xs = floor_points(5, 25);
  const std::vector<sv::PointIrradiance> e = at_floor_points(s, sol, xs);
  const double ci = std::cos(20 * pi / 180), co = std::cos(40 * pi / 180);
  int inside = 0, outside = 0, between = 0;
  for (std::size_t i = 0; i < xs.size(); ++i) {
    const double d = sc::length(p - xs[i]), cos_t = p.z / d, full = p.z / (d * d * d);
    if (cos_t >= ci) {
      ++inside;
      EXPECT_NEAR(e[i].direct.g / full, 1, 1e-12) << i;
    } else if (cos_t <= co) {
      ++outside;
      EXPECT_EQ(e[i].direct.g, 0) << i;
    } else {
      ++between;
      const double ramp = (cos_t - co) / (ci - co);
      EXPECT_NEAR(e[i].direct.g / full, ramp * ramp, 1e-12) << i;
    }
  }
  EXPECT_GT(inside, 4);
  EXPECT_GT(outside, 4);
  EXPECT_GT(between, 4);
  const double flux = 2 * pi * ((1 - ci) + (ci - co) / 3);
  EXPECT_NEAR(sol.total_power.g / flux, 1, 1e-15);
}

// The same spot's particles: the floor inside the outer cone receives its whole flux
// (the floor is wider than the cone), split by the falloff: each triangle within the
// inner cone's footprint gets I times its solid angle.
TEST(Lights, ASpotsParticlesFollowItsFalloff) {
  sc::SceneDescription s_d = floor_scene(4, 16, 0);
  const sc::Vec3 p{0, 0, 2};
  s_d.light_sources = {spot(p, {0, 0, -1}, 30, 50, {1, 1, 1})};
  sc::Scene s(std::move(s_d));
  const sv::Solution sol = trace(s, 1 << 18, 4, sv::Termination::Truncated);
  double sum = 0;
  for (std::uint32_t t = 0; t < s.triangle_count(); ++t) sum += sv::incoming_power(sol, t, 1);
  // Everything lands: the outer cone's footprint (radius 2.4) lies inside the floor.
  EXPECT_NEAR(sum / sol.total_power.g, 1, 1e-12);
  const double ci = std::cos(30 * pi / 180);
  int checked = 0;
  for (std::uint32_t t = 0; t < s.triangle_count(); ++t) {
    bool in = true;
    for (int k = 0; k < 3; ++k) in = in && p.z / sc::length(p - s.vertex(t, k)) >= ci;
    if (!in) continue;
    ++checked;
    const double exact = solid_angle(p, s.vertex(t, 0), s.vertex(t, 1), s.vertex(t, 2));
    // As for the point light (about 1% of the paths a triangle): measured at most 0.35%.
    EXPECT_NEAR(sv::incoming_power(sol, t, 1) / exact, 1, 0.01) << t;
  }
  EXPECT_GE(checked, 8);
}

// A directional light gives E cos(theta) on the floor, in both passes.
TEST(Lights, ADirectionalLightGivesItsIlluminanceTimesTheCosine) {
  sc::SceneDescription s_d = floor_scene(3, 3, 0);
  sc::Light sun;
  sun.kind = sc::Light::Kind::Directional;
  sun.name = "sun";
  const double theta = 35 * pi / 180;
  sun.direction = {std::sin(theta), 0, -std::cos(theta)};
  sun.irradiance = {100, 50, 25};
  s_d.light_sources = {sun};
  sc::Scene s(std::move(s_d));
  const sv::Solution sol = trace(s, 1 << 18, 4, sv::Termination::Truncated);
  const std::vector<sc::Vec3> xs = floor_points(3, 7);
  const std::vector<sv::PointIrradiance> e = at_floor_points(s, sol, xs);
  for (std::size_t i = 0; i < xs.size(); ++i) EXPECT_NEAR(e[i].direct.r / (100 * std::cos(theta)), 1, 1e-12) << i;
  // The particles: each triangle's irradiance is E cos(theta), to the births' error on the
  // disc (each triangle takes about 1.6% of them; as for the point light, 1%).
  for (std::uint32_t t = 0; t < s.triangle_count(); ++t)
    EXPECT_NEAR(sv::incoming_power(sol, t, 2) / s.area()[t] / (25 * std::cos(theta)), 1, 0.01) << t;
  // The light enters over the bounding sphere's disc: power E pi R^2, the rest escapes.
  const double R = 0.5 * s.bounds().diagonal();
  EXPECT_NEAR(sol.total_power.r / (100 * pi * R * R), 1, 1e-15);
}

// A closed room of reflectance rho lit by a point, or a spot and a luminaire of a
// EULUMDAT file: truncated walks deposit what they emit times 1 + rho + ... + rho^M, exactly
// (power is an integer of 2^-60 units: each reflection's rounding is below 1e-17 of it),
// and emitted = absorbed + escaped + truncated to the last bit. With one light every path
// emits Phi / N: the mean illuminance is Phi / (A (1 - rho)) to rounding. With two, the
// paths' share of each is the Sobol first coordinate's, within 1 / N (6e-5) of the powers'.
TEST(Lights, AClosedRoomHoldsTheLightsExactFlux) {
  for (const bool two : {false, true}) {
    sc::SceneDescription s_d = closed_room(3, 0.6);
    s_d.light_sources = {two ? spot({0.1, 0.2, 0.9}, {0.2, -0.1, -1}, 15, 60, {3, 2, 1}) : point({0.1, 0.2, 0.3}, {3, 2, 1})};
    if (two) s_d.light_sources.push_back(luminaire({-0.3, 0.1, 0.5}, "isym3.ldt"));
    sc::Scene s(std::move(s_d));
    const std::uint32_t M = 80;  // 0.6^81 = 1e-18: the tail is below rounding
    const std::uint64_t paths = 1 << 14;
    const sv::Solution sol = trace(s, paths, M, sv::Termination::Truncated);
    const sv::Tallies& T = sol.tallies;
    for (std::size_t c = 0; c < 3; ++c) EXPECT_TRUE(T.emitted[c] == T.absorbed[c] + T.escaped[c] + T.truncated[c]) << c;
    EXPECT_TRUE(T.escaped[0] == 0);  // closed: nothing leaves
    double phi = 0;
    for (const sc::Light& l : s.light_sources()) phi += sc::intensity_solid_angle(l) * l.intensity.r;
    const double emitted = static_cast<double>(T.emitted[0]) / sv::kPowerScale * sol.total_power.r / paths;
    double incoming = 0;
    for (std::uint32_t t = 0; t < s.triangle_count(); ++t) incoming += sv::incoming_power(sol, t, 0);
    EXPECT_NEAR(incoming / (emitted / (1 - 0.6)), 1, 1e-12) << two;
    EXPECT_NEAR(emitted / phi, 1, two ? 1.0 / paths : 1e-12) << two;
    EXPECT_NEAR(incoming / s.total_area() / (phi / (s.total_area() * (1 - 0.6))), 1, two ? 1.0 / paths : 1e-12) << two;
  }
}

// A photometric file's light on a black floor: E = I(C, gamma) cos(gamma) / d^2 at every
// point, C and gamma in the documented orientation (C = 90 along cross(-nadir, c0) = +y;
// types B and A in theirs), to rounding (the solver's angles come from atan2 of other
// products: 1e-9).
TEST(Lights, AGoniometricLightGivesItsTablesIntensity) {
  for (const char* file : kLuminaires) {
    SCOPED_TRACE(file);
    sc::SceneDescription s_d = floor_scene(5, 4, 0);
    const sc::Light l = luminaire({0.2, -0.1, 2}, file);
    s_d.light_sources = {l};
    sc::Scene s(std::move(s_d));
    const sv::Solution sol = trace(s, 1 << 12, 4, sv::Termination::Truncated);
    const std::vector<sc::Vec3> xs = floor_points(5, 11);
    const std::vector<sv::PointIrradiance> e = at_floor_points(s, sol, xs);
    double asymmetry_x = 0, asymmetry_y = 0;
    for (std::size_t i = 0; i < xs.size(); ++i) {
      const double d = sc::length(l.position - xs[i]);
      const double exact = candela_from(l, xs[i]) * (l.position.z / d) / (d * d);
      EXPECT_NEAR(e[i].direct.g / exact, 1, 1e-9) << i;
      // The tables are not symmetric about the planes x = const and (but the laterally
      // symmetric one) y = const through the light: a mirrored orientation would fail.
      const sc::Vec3 mirrored_x{2 * l.position.x - xs[i].x, xs[i].y, 0}, mirrored_y{xs[i].x, 2 * l.position.y - xs[i].y, 0};
      asymmetry_x = std::max(asymmetry_x, std::abs(candela_from(l, mirrored_x) / candela_from(l, xs[i]) - 1));
      asymmetry_y = std::max(asymmetry_y, std::abs(candela_from(l, mirrored_y) / candela_from(l, xs[i]) - 1));
    }
    EXPECT_GT(asymmetry_x, 0.05);
    if (std::string(file).find("symmetric") == std::string::npos) {
      EXPECT_GT(asymmetry_y, 0.05);
    }
    EXPECT_NEAR(sol.total_power.r / l.table->flux, 1, 1e-12);  // the portable integral and libm's
  }
}

// Its particles follow the table: each floor triangle receives the integral of I over the
// solid angle it subtends (a 48 x 48 subdivision of it, midpoints: below 1e-4), within the
// births' error (as for the point light: measured at most 0.3% at 2^18 paths).
TEST(Lights, AGoniometricLightsParticlesFollowItsTable) {
  for (const char* file : kLuminaires) {
    SCOPED_TRACE(file);
    sc::SceneDescription s_d = floor_scene(3, 2, 0);
    const sc::Light l = luminaire({0.4, 0.3, 1.5}, file);
    s_d.light_sources = {l};
    sc::Scene s(std::move(s_d));
    const sv::Solution sol = trace(s, 1 << 18, 4, sv::Termination::Truncated);
    for (std::uint32_t t = 0; t < s.triangle_count(); ++t) {
      const sc::Vec3 A = s.vertex(t, 0), B = s.vertex(t, 1), C = s.vertex(t, 2);
      const int n = 48;
      double exact = 0;
      auto at = [&](int i, int j) { return A + (double(i) / n) * (B - A) + (double(j) / n) * (C - A); };
      for (int i = 0; i < n; ++i)
        for (int j = 0; i + j < n; ++j) {
          const sc::Vec3 p = at(i, j), q = at(i + 1, j), r = at(i, j + 1);
          exact += candela_from(l, (1.0 / 3) * (p + q + r)) * solid_angle(l.position, p, q, r);
          if (i + j + 1 < n) {
            const sc::Vec3 u = at(i + 1, j + 1);
            exact += candela_from(l, (1.0 / 3) * (q + u + r)) * solid_angle(l.position, q, u, r);
          }
        }
      EXPECT_NEAR(sv::incoming_power(sol, t, 0) / exact, 1, 0.01) << t;
    }
  }
}

// A sky's samples at points: 64 x 16 a point.
std::vector<sv::PointIrradiance> sky_points(const sc::Scene& s, const sv::Solution& sol, const std::vector<sc::Vec3>& xs) {
  return at_floor_points(s, sol, xs, 64, 16);
}

// An unobstructed floor under a sky of horizontal illuminance E_h gets E_h, in both
// passes, for the uniform and the overcast sky. The gather pass samples the sky by cosine:
// exact for the uniform one (each sample is pi L); the overcast one's samples spread by a
// factor 3 (Lz / 3 at the horizon to Lz at the zenith), and 1024 scrambled Sobol samples
// a point put the mean within 2e-5 (measured): 1% is far outside. The particles: a birth
// takes four coordinates (the disc, the direction), and each triangle an eighth of the
// floor: measured at most 0.6% off at 2^18 paths (0.34% at 2^21 on a finer floor: the
// error falls as the paths grow, no bias), 1.5% allowed.
TEST(Lights, AnUnobstructedFloorUnderASkyGetsItsHorizontalIlluminance) {
  for (const auto model : {sc::Light::SkyModel::Uniform, sc::Light::SkyModel::Overcast}) {
    sc::SceneDescription s_d = floor_scene(3, 2, 0);
    s_d.light_sources = {sky(model, 100)};
    sc::Scene s(std::move(s_d));
    const sv::Solution sol = trace(s, 1 << 18, 4, sv::Termination::Truncated);
    const std::vector<sc::Vec3> xs = floor_points(3, 4);
    const std::vector<sv::PointIrradiance> e = sky_points(s, sol, xs);
    for (std::size_t i = 0; i < xs.size(); ++i)
      EXPECT_NEAR(e[i].direct.r / 100, 1, model == sc::Light::SkyModel::Uniform ? 1e-12 : 0.01) << i;
    for (std::uint32_t t = 0; t < s.triangle_count(); ++t)
      EXPECT_NEAR(sv::incoming_power(sol, t, 0) / s.area()[t] / 100, 1, 0.015) << t;
    // The sky's power through the bounding sphere's disc: pi R^2 times 2 E_h or 12 E_h / 7.
    const double R = 0.5 * s.bounds().diagonal();
    EXPECT_NEAR(sol.total_power.r / (pi * R * R * 100 * (model == sc::Light::SkyModel::Uniform ? 2 : 12.0 / 7)), 1, 1e-15);
  }
}

// A black box whose ceiling has a square opening, under a uniform sky: the floor's centre
// gets E_h times the configuration factor of the opening (a differential area below the
// centre of a parallel square; four corner rectangles, Howell's catalogue C-11).
TEST(Lights, AUniformSkyThroughASquareOpeningGivesItsFormFactor) {
  sc::SceneDescription s_d = closed_room(4, 0);
  // Remove the ceiling's (z = +1) four middle cells: a 1 x 1 opening at the centre.
  std::vector<std::array<std::uint32_t, 3>> kept;
  for (std::size_t t = 0; t < s_d.triangles.size(); ++t) {
    const sc::Vec3 c =
        (1.0 / 3) * (s_d.vertices[s_d.triangles[t][0]] + s_d.vertices[s_d.triangles[t][1]] + s_d.vertices[s_d.triangles[t][2]]);
    if (c.z > 0.99 && std::abs(c.x) < 0.5 && std::abs(c.y) < 0.5) continue;
    kept.push_back(s_d.triangles[t]);
  }
  s_d.triangles = kept;
  s_d.triangle_material.assign(kept.size(), 0);
  s_d.light_sources = {sky(sc::Light::SkyModel::Uniform, 100)};
  sc::Scene s(std::move(s_d));
  const sv::Solution sol = trace(s, 1 << 12, 4, sv::Termination::Truncated);
  // The floor's centre, 2 below the opening of half-side 0.5: X = Y = 0.5 / 2.
  const double X = 0.25, Y = 0.25;
  const double corner = (X / std::sqrt(1 + X * X) * std::atan(Y / std::sqrt(1 + X * X)) +
                         Y / std::sqrt(1 + Y * Y) * std::atan(X / std::sqrt(1 + Y * Y))) /
                        (2 * pi);
  const std::vector<sv::PointIrradiance> e = sky_points(s, sol, {{0, 0, -0.999}});
  // The opening subtends 7% of the cosine-weighted hemisphere: of 1024 samples about 73
  // pass, stratified (scrambled Sobol): measured 0.3% off; 5% holds it
  // (a wrong factor, the opening's solid angle over 2 pi, is 14% off).
  EXPECT_NEAR(e[0].direct.r / (100 * 4 * corner), 1, 0.05);
}

// An eye ray that leaves the scene sees the sky: a camera looking up from a floor sees the
// uniform sky's luminance E_h / pi in every pixel.
TEST(Lights, EyeRaysThatEscapeSeeTheSky) {
  sc::SceneDescription s_d = floor_scene(3, 1, 0.5);
  s_d.light_sources = {sky(sc::Light::SkyModel::Uniform, 100)};
  sc::Scene s(std::move(s_d));
  const sv::Solution sol = trace(s, 1 << 10, 4, sv::Termination::Truncated);
  const sc::RayCaster caster(s);
  const sc::Camera cam = qmcrad::test::looking_up({0, 0, 1}, 60, 8);
  sv::RenderOptions o;
  o.spp = 1;
  const sv::RenderedImage img = sv::render(s, caster, sol, cam, o);
  for (const float v : img.rgb) EXPECT_NEAR(v, 100 / pi, 1e-5);
}

// The emitter interface's delta kinds: an incident sample the same for every (u1, u2),
// equal to the unoccluded contribution; a spot lights only inside its outer cone.
TEST(Lights, DeltaEmittersAreOneDirectionAndTheirContributionIsExact) {
  sc::SceneDescription s_d = floor_scene(1, 1, 0.5);
  s_d.light_sources = {point({0, 0, 1}, {1, 1, 1}), spot({0, 0, 1}, {0, 0, -1}, 10, 20, {1, 1, 1})};
  sc::Scene s(std::move(s_d));
  const sv::detail::Emitters e(s);
  ASSERT_EQ(e.size(), 2u);  // the floor does not emit
  EXPECT_TRUE(e.delta(0) && e.delta(1));
  EXPECT_EQ(e.ref(0).kind, sv::EmitterKind::Point);
  EXPECT_EQ(e.ref(1).kind, sv::EmitterKind::Spot);
  const sc::Vec3 x{0.1, 0.05, 0}, n{0, 0, 1};
  for (std::size_t k = 0; k < 2; ++k) {
    const sv::detail::EmitterView v = e.view(k, x, n);
    const sv::detail::Incident a = e.incident(v, x, 0.1, 0.9, 1e-9), b = e.incident(v, x, 0.7, 0.2, 1e-9);
    ASSERT_TRUE(a.valid);
    EXPECT_EQ(a.radiance, b.radiance);
    EXPECT_NEAR(sc::dot(n, a.direction) * a.radiance.sum(), e.unoccluded(k, x, n), 1e-15);
  }
  EXPECT_FALSE(e.illuminates(1, {0.9, 0, 0}));  // 42 degrees off the axis: outside the outer cone
  // Births from the spot stay inside its outer cone.
  for (int i = 0; i < 1000; ++i) {
    const sv::detail::Emission em = e.emit(e.ref(1), 0.5, 0.5, (i + 0.5) / 1000, std::fmod(0.618034 * i, 1.0));
    EXPECT_FALSE(em.cosine);
    EXPECT_EQ(em.triangle, sv::kNoTriangle);
    EXPECT_GE(-em.d.z, std::cos(20 * pi / 180) - 1e-12);
  }
}

// Every kind declares its type (pbrt-v4's light types), and the passes ask it: the delta
// ones are the point-like and the parallel light; escaping rays see the infinite ones only.
TEST(Lights, EveryKindDeclaresItsTypeAndEscapingRaysSeeTheInfiniteOnes) {
  sc::SceneDescription s_d = floor_scene(1, 1, 0.5);
  s_d.materials.push_back({"lamp", sc::MaterialKind::Diffuse, {0, 0, 0}, {1, 1, 1}});
  s_d.triangle_material[1] = 1;
  sc::Light sun;
  sun.kind = sc::Light::Kind::Directional;
  sun.direction = {0, 0, -1};
  sun.irradiance = {10, 10, 10};
  s_d.light_sources = {point({0, 0, 1}, {1, 1, 1}), spot({0, 0, 1}, {0, 0, -1}, 10, 20, {1, 1, 1}), sun,
                       luminaire({0, 0, 1}, "down.ies"), sky(sc::Light::SkyModel::Overcast, 100)};
  const sc::Scene s(s_d);
  const sv::detail::Emitters e(s);
  ASSERT_EQ(e.size(), 6u);
  const sv::EmitterType expected[] = {sv::EmitterType::Area,          sv::EmitterType::DeltaPosition,
                                      sv::EmitterType::DeltaPosition, sv::EmitterType::DeltaDirection,
                                      sv::EmitterType::DeltaPosition, sv::EmitterType::Infinite};
  for (std::size_t k = 0; k < e.size(); ++k) {
    EXPECT_EQ(e.type(k), expected[k]) << k;
    EXPECT_EQ(e.delta(k), k >= 1 && k <= 4) << k;
  }
  // An escaping ray sees the overcast sky's luminance (any length of direction), nothing
  // below the horizon; the parallel light is a delta: no ray sees it.
  for (const sc::Vec3 d : {sc::Vec3{0, 0, 2}, sc::Vec3{1, 0, 1}, sc::Vec3{0, 1, -0.5}, sc::Vec3{0, 0, -1}})
    EXPECT_EQ(e.escaped(d), sc::sky_radiance(s.light_sources()[4], (1 / sc::length(d)) * d));
  s_d.light_sources.pop_back();
  EXPECT_EQ(sv::detail::Emitters(sc::Scene(s_d)).escaped({0, 0, -1}), sc::Color{});
}

// A downlight's table (gamma 0-90) sends no particle upward, and its births are the same
// for the same coordinates (sincos_2pi and Newton's iterations: no libm).
TEST(Lights, AGoniometricLightsBirthsStayInsideItsTable) {
  sc::SceneDescription s_d = floor_scene(1, 1, 0.5);
  s_d.light_sources = {luminaire({0, 0, 1}, "down.ies")};
  sc::Scene s(std::move(s_d));
  const sv::detail::Emitters e(s);
  ASSERT_EQ(e.ref(0).kind, sv::EmitterKind::Goniometric);
  for (int i = 0; i < 4096; ++i) {
    const double u0 = (i + 0.5) / 4096, u2 = std::fmod(0.618034 * i, 1.0), u3 = std::fmod(0.754878 * i, 1.0);
    const sv::detail::Emission em = e.emit(e.ref(0), u0, 0.5, u2, u3);
    EXPECT_NEAR(sc::length(em.d), 1, 1e-15);
    EXPECT_LE(em.d.z, 1e-15) << i;  // gamma <= 90: not above the horizon
    const sv::detail::Emission again = e.emit(e.ref(0), u0, 0.5, u2, u3);
    EXPECT_EQ(em.d, again.d);
  }
}

// Every rule evaluates each delta light at every eye sample, once,
// with the weight of the light samples it stands for; the rule's own choice is among the other emitters.
TEST(LightRules, DeltaLightsAreEvaluatedAtEverySample) {
  const sc::Scene office = qmcrad::test::data_scene("office");
  sc::SceneDescription s_d = office.description();
  const sc::Vec3 centre = office.bounds().centre();
  s_d.light_sources = {point(centre, {1, 1, 1}), spot(centre, {0, -1, 0}, 10, 30, {1, 1, 1})};
  sc::Scene s(std::move(s_d));
  const sv::detail::Emitters e(s);
  const std::uint32_t first_delta = static_cast<std::uint32_t>(e.size() - 2);
  const sc::Vec3 x = s.bounds().centre() + sc::Vec3{0, -0.45 * (s.bounds().hi.y - s.bounds().lo.y), 0}, n{0, 1, 0};
  for (const sv::LightChoice choice :
       {sv::LightChoice::All, sv::LightChoice::Stratified, sv::LightChoice::Local, sv::LightChoice::Permutation}) {
    sv::RenderOptions o;
    o.spp = 4;
    o.light_samples = 3;
    o.light_choice = choice;
    const auto rule = sv::detail::make_light_rule(e, o, o.spp);
    sv::detail::LightScratch scratch;
    sv::detail::LightPicks picks;
    for (std::uint64_t p = 0; p < 8; ++p) {
      rule->begin_pixel(p, scratch);
      for (std::uint32_t j = 0; j < o.spp; ++j) {
        rule->sample({x, n, p, j, scratch}, picks);
        int deltas = 0, others = 0;
        for (const auto& pick : picks.picks) {
          if (pick.emitter >= first_delta) {
            ++deltas;
            EXPECT_EQ(pick.weight, 3.0);
            EXPECT_EQ(pick.count, 1u);
          } else {
            ++others;
          }
        }
        EXPECT_EQ(deltas, 2) << sv::light_choice_name(choice);
        EXPECT_GT(others, 0) << sv::light_choice_name(choice);
      }
    }
    EXPECT_EQ(rule->pmf({x, n, 0, 0, scratch}, first_delta), 1.0);
  }
}

namespace {

// A CIE sky of type t and diffuse horizontal irradiance e_h (z up), its ground of
// reflectance rho lit by it and a sun of direct normal irradiance e_n at altitude alt
// (degrees; none where e_n is 0).
std::vector<sc::Light> daylight_lights(int t, double e_h, double e_n, double alt, double rho) {
  const double a = alt * pi / 180;
  const sc::Vec3 to_sun{std::cos(a) * std::cos(0.6), std::cos(a) * std::sin(0.6), std::sin(a)};
  sc::Light l = sky(sc::Light::SkyModel::Cie, e_h);
  l.cie_type = t;
  l.sun = to_sun;
  l.ground = (rho / pi * (e_h + e_n * std::sin(a))) * sc::Color{1, 1, 1};
  std::vector<sc::Light> out{l};
  if (e_n > 0) {
    sc::Light s;
    s.kind = sc::Light::Kind::Sun;
    s.name = "sun";
    s.direction = -1.0 * to_sun;
    s.irradiance = {e_n, e_n, e_n};
    out.push_back(s);
  }
  return out;
}

// The irradiance at points of normal n at the defaults of --points (RenderOptions{}).
std::vector<sv::PointIrradiance> at_points(const sc::Scene& s, const std::vector<sc::Vec3>& xs, sc::Vec3 n) {
  const sc::RayCaster caster(s);
  const sv::Solution sol = trace(s, 1 << 10, 1, sv::Termination::Truncated);
  std::vector<sv::IrradiancePoint> pts;
  for (const sc::Vec3& x : xs) pts.push_back({x, n});
  sv::RenderOptions o;
  o.threads = 2;
  return sv::irradiance_at(s, caster, sol, pts, o);
}

}  // namespace

// Each daylight emitter's gather samples average to its exact unoccluded contribution (the
// sky's by a 128 x 256 midpoint rule, the sun's in closed form or, where the plane cuts
// its disc, by its ring integral): facing up, tilted, vertical, facing down, and a plane
// through the sun's disc. 2^14 pseudo-random samples; the sky's estimates spread by a few
// per cent about their mean (its table follows L cos), the ground's and the sun's (nearly)
// not: 1% is far outside the noise, and a wrong density or weight is 10% off or more.
TEST(Lights, DaylightSamplesAverageToTheirUnoccludedContribution) {
  sc::SceneDescription s_d = floor_scene(3, 1, 0);
  s_d.light_sources = daylight_lights(12, 100, 800, 35, 0.2);
  const sc::Scene s(std::move(s_d));
  const sv::detail::Emitters e(s);
  ASSERT_EQ(e.size(), 3u);  // the sky, its ground, the sun (the floor emits nothing)
  const sc::Vec3 to_sun = -1.0 * s.light_sources()[1].direction;
  const sc::Vec3 edge = sv::detail::normalized(sc::cross(to_sun, {0, 0, 1}));  // a plane through the sun
  for (const sc::Vec3 n :
       {sc::Vec3{0, 0, 1}, sv::detail::normalized({1, 0.5, 1}), sc::Vec3{0, -1, 0}, sc::Vec3{0, 0, -1}, edge}) {
    for (std::size_t k = 0; k < e.size(); ++k) {
      const double exact = e.unoccluded(k, {0, 0, 1}, n);
      if (!(exact > 0)) continue;
      // Through the sun's disc the estimate is 0 on half of it and L Omega sin t cos p on the
      // other: its relative spread is 1.2, 0.9% at 2^14 samples; 4% there.
      const double tolerance = k == 2 && std::abs(sc::dot(n, to_sun)) < 1e-12 ? 0.04 : 0.01;
      EXPECT_NEAR(qmcrad::test::mean_incident(e, k, {0, 0, 1}, n, 1 << 14) / exact, 1, tolerance)
          << k << " " << n.x << " " << n.y << " " << n.z;
    }
  }
  // A plane through the sun's centre sees half its disc: the integral of L sin t cos p over
  // it, L 2 r^3 / 3 with L = E / (pi r^2) to first order: E 2 r / (3 pi), summed over the
  // three channels (the terms dropped are of order r^2, 2e-5).
  const double r = s.light_sources()[1].angular_radius;
  EXPECT_NEAR(e.unoccluded(2, {0, 0, 1}, edge) / (3 * 800 * 2 * r / (3 * pi)), 1, 1e-4);
}

// An unobstructed horizontal plane under every kind of CIE sky with the sun gets
// E_dh + E_dn sin(altitude) at the defaults of --points (4 samples a point, each the mean
// of 16 of the sky's directions, kSkySamplesAtPoints): the sun's disc exactly (its cosine
// is the same to 1e-5 over the disc), the sky through its table of 256 x 128 cells, each
// sample L(w) cos / pdf within a few tenths of a per cent of the mean. 0.5%: the issue's
// floor; measured at most 0.18%.
TEST(Lights, AnUnobstructedPlaneGetsItsDaylightAtTheDefaults) {
  for (const int t : {1, 5, 8, 12, 15}) {
    sc::SceneDescription s_d = floor_scene(3, 1, 0);
    s_d.light_sources = daylight_lights(t, 10000, 60000, 40, 0.2);
    const sc::Scene s(std::move(s_d));
    const std::vector<sc::Vec3> xs = floor_points(3, 3);
    const std::vector<sv::PointIrradiance> e = at_points(s, xs, {0, 0, 1});
    const double exact = 10000 + 60000 * std::sin(40 * pi / 180);
    for (std::size_t i = 0; i < xs.size(); ++i) EXPECT_NEAR(e[i].direct.r / exact, 1, 0.005) << t << " " << i;
  }
}

// The same for Perez skies of clear, intermediate and overcast days (irradiances in W/m^2
// through the efficacy model): E_dh + E_dn sin(altitude) within 0.5% at the defaults. The
// intermediate sky's circumsolar peak (c = 22, d = -5.8) varies by 7% across a table cell
// near the sun: one direction a light sample was 0.57% off; with 16, measured 0.23%.
TEST(Lights, AnUnobstructedPlaneGetsAPerezSkysDaylightAtTheDefaults) {
  for (const auto& [dn, dh] : std::initializer_list<std::array<double, 2>>{{800, 100}, {300, 200}, {0, 150}}) {
    sc::PerezInput in;
    in.sun_zenith_deg = 50;
    in.direct_normal = dn;
    in.diffuse_horizontal = dh;
    in.illuminance = false;
    const sc::PerezSky p = sc::perez_sky(in);
    sc::SceneDescription s_d = floor_scene(3, 1, 0);
    s_d.light_sources = daylight_lights(1, p.diffuse_horizontal_illuminance, p.direct_normal_illuminance, 40, 0.2);
    s_d.light_sources[0].sky_model = sc::Light::SkyModel::Perez;
    s_d.light_sources[0].perez = p.coefficients;
    const sc::Scene s(std::move(s_d));
    const std::vector<sc::Vec3> xs = floor_points(3, 3);
    const std::vector<sv::PointIrradiance> e = at_points(s, xs, {0, 0, 1});
    const double exact = p.diffuse_horizontal_illuminance + p.direct_normal_illuminance * std::sin(40 * pi / 180);
    for (std::size_t i = 0; i < xs.size(); ++i) EXPECT_NEAR(e[i].direct.r / exact, 1, 0.005) << dn << " " << i;
  }
}

// A vertical plane sees half the sky and half the ground: the sky's integral over its half
// (the emitter's unoccluded contribution, checked above) plus pi L_g / 2, at the defaults
// (4 samples a point, 16 directions each), the points off a speck of floor. The plane's
// horizon cuts the sky table's cells and the cosine varies along them, so that its samples
// spread more than a horizontal plane's: measured within 0.62% of the exact value over
// these points (0.13% at 64 directions a sample, 1e-4 at 1024: no bias); 1%.
TEST(Lights, AVerticalPlaneGetsItsSkyAndHalfItsGround) {
  sc::SceneDescription s_d = floor_scene(0.01, 1, 0);  // a speck: the scene needs geometry, the points see past it
  s_d.light_sources = daylight_lights(3, 10000, 0, 40, 0.2);
  const sc::Scene s(std::move(s_d));
  const sv::detail::Emitters em(s);
  const sc::Vec3 n{0, -1, 0};
  const double exact = em.unoccluded(0, {0, 0, 1}, n) + pi * s.light_sources()[0].ground.r / 2 * 3;
  const std::vector<sc::Vec3> xs = {{3, 0.2, 1}, {-3, 1, 1.5}, {2, -4, 0.5}};
  const std::vector<sv::PointIrradiance> e = at_points(s, xs, n);
  for (std::size_t i = 0; i < xs.size(); ++i) EXPECT_NEAR(e[i].direct.sum() / exact, 1, 0.01) << i;
}
