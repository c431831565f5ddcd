// The particle pass with a sky basis (particle.hpp's SkyBasis: daylight coefficients):
// every particle of a sky belongs to the patch it comes from, of the ground to the ground,
// and its deposits are kept apart per basis function besides their sum.

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "qmcrad/scene/photometry.hpp"
#include "qmcrad/scene/ray_caster.hpp"
#include "qmcrad/scene/sky.hpp"
#include "qmcrad/scene/sky_patches.hpp"
#include "qmcrad/scene/weather.hpp"
#include "qmcrad/solver/annual.hpp"
#include "qmcrad/solver/render.hpp"
#include "qmcrad/solver/solution_file.hpp"
#include "qmcrad/solver/solve.hpp"

#include "scene_builders.hpp"

namespace sc = qmcrad::scene;
namespace sv = qmcrad::solver;
using std::numbers::pi;

namespace {

// The patches in the frame the builders' skies use: z up, north +y.
sv::SkyBasis basis_of(int mf) {
  sv::SkyBasis b;
  b.patches = sc::SkyPatches(mf);
  b.site.up = {0, 0, 1};
  b.site.north = {0, 1, 0};
  return b;
}

// A grey floor with a grey box on it (its walls and top), under a uniform sky of 1000 W/m^2
// on a horizontal plane and its ground of the same radiance: light from every patch, the
// ground's onto the box's sides, and interreflection between floor and box.
sc::Scene floor_and_box() {
  sc::SceneDescription d = qmcrad::test::floor_scene(3, 6, 0.5);
  const auto base = static_cast<std::uint32_t>(d.vertices.size());
  const double h = 0.8;
  for (const double z : {0.0, 1.0})
    for (const auto& [x, y] : {std::pair{-h, -h}, {h, -h}, {h, h}, {-h, h}}) d.vertices.push_back({x, y, z});
  // The box's four sides (facing out) and top (facing up): corners 0-3 below, 4-7 above.
  const std::uint32_t quads[5][4] = {{0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}, {4, 5, 6, 7}};
  for (const auto& q : quads) {
    d.triangles.push_back({base + q[0], base + q[1], base + q[2]});
    d.triangles.push_back({base + q[0], base + q[2], base + q[3]});
    d.triangle_material.insert(d.triangle_material.end(), 2, 0);
  }
  sc::Light sky = qmcrad::test::sky(sc::Light::SkyModel::Uniform, 1000);
  sky.ground = (1000 / pi) * sc::Color{1, 1, 1};
  d.light_sources = {sky};
  return sc::Scene(std::move(d));
}

sv::Solution solve(const sc::Scene& s, const sv::SkyBasis* basis, sv::RefineMode mode, std::uint64_t paths) {
  const sc::RayCaster caster(s);
  sv::SolverSettings settings;
  settings.sequence = "sobol-owen";
  sv::SolveOptions o;
  o.paths = paths;
  o.refine.mode = mode;
  o.refine.level = 1;  // Uniform: every triangle in 4
  o.refine.pilot_paths = 1 << 16;
  o.threads = 2;
  o.basis = basis;
  sv::Solver solver(s, caster, settings, o);
  return solver.run();
}

}  // namespace

// The bookkeeping: the same paths with and without a basis give the same tallies to the
// bit, and the basis's functions sum to them surface by surface: on the scene's triangles,
// after an auto refinement's pilot (whose paths a basis traces again: here it splits
// nothing, and the run equals the plain one), and on elements.
TEST(SkyBasis, ItsTalliesSumToThePlainPassBitForBit) {
  const sc::Scene s = floor_and_box();
  const sv::SkyBasis b = basis_of(1);
  const sv::Solution plain = solve(s, nullptr, sv::RefineMode::None, 1 << 17);
  for (const sv::RefineMode mode : {sv::RefineMode::None, sv::RefineMode::Auto, sv::RefineMode::Uniform}) {
    const sv::Solution kept = solve(s, &b, mode, 1 << 17);
    ASSERT_TRUE(kept.basis);
    EXPECT_EQ(kept.tallies.paths, std::uint64_t{1} << 17);
    const std::size_t surfaces = kept.tallies.incoming.size();
    ASSERT_EQ(kept.tallies.basis.size(), surfaces * b.size());
    for (std::size_t i = 0; i < surfaces; ++i)
      for (std::size_t c = 0; c < 3; ++c) {
        sv::Tally sum = 0;
        for (std::size_t k = 0; k < b.size(); ++k) sum += kept.tallies.basis[k * surfaces + i][c];
        ASSERT_TRUE(sum == kept.tallies.incoming[i][c]) << i;
      }
    for (std::size_t c = 0; c < 3; ++c) EXPECT_TRUE(kept.tallies.emitted[c] == plain.tallies.emitted[c]);
    EXPECT_EQ(kept.per_triangle(), mode != sv::RefineMode::Uniform);
    if (kept.per_triangle()) {
      EXPECT_TRUE(kept.tallies.incoming == plain.tallies.incoming);
      EXPECT_EQ(kept.reflected, plain.reflected);
    }
    // The ground's light reaches the box's sides, every patch's something.
    double ground = 0;
    for (std::size_t i = 0; i < surfaces; ++i) ground += static_cast<double>(kept.tallies.basis[i][0]);
    EXPECT_GT(ground, 0);
    ASSERT_EQ(kept.basis_reflected.size(), kept.reflected.size() * b.size());
  }
}

// Each function's own light: on an open black floor a patch of the sky of radiance L
// brings L times its cosine integral to every unit of area, and the ground nothing (it
// lights the floor's back). Per row of MF 2's patches (12 to 60 patches; the zenith's cap,
// 0.3% of the light, with the row below it) the floor's irradiance at 2^18 paths within
// 1% of that (measured: within 0.51%, the cap and its row).
TEST(SkyBasis, EachPatchBringsItsOwnLight) {
  sc::SceneDescription d = qmcrad::test::floor_scene(2, 2, 0);
  const double e_h = 1000;
  d.light_sources = {qmcrad::test::sky(sc::Light::SkyModel::Uniform, e_h)};
  const sc::Scene s(std::move(d));
  const sv::SkyBasis b = basis_of(2);
  const sv::Solution sol = solve(s, &b, sv::RefineMode::None, 1 << 18);
  const std::size_t surfaces = sol.tallies.incoming.size();
  double area = 0;
  for (std::uint32_t t = 0; t < s.triangle_count(); ++t) area += s.area()[t];
  auto irradiance = [&](std::size_t k) {  // W/m^2 of function k on the floor
    double p = 0;
    for (std::uint32_t t = 0; t < s.triangle_count(); ++t)
      p += static_cast<double>(sol.tallies.basis[k * surfaces + t][0]) / sv::kPowerScale;
    return p * sol.total_power.r / static_cast<double>(sol.tallies.paths) / area;
  };
  EXPECT_EQ(irradiance(0), 0);
  const double L = e_h / pi;
  std::size_t k = 0;
  for (int row = 0; k < b.patches.size(); ++row) {
    double got = 0, expected = 0;
    const double alt = b.patches.bounds(static_cast<int>(k)).alt_lo;
    for (; k < b.patches.size() && (b.patches.bounds(static_cast<int>(k)).alt_lo == alt || k + 1 == b.patches.size()); ++k) {
      got += irradiance(k + 1);
      expected += L * b.patches.cosine_integral(static_cast<int>(k));
    }
    EXPECT_NEAR(got / expected, 1, 0.01) << "row " << row;
  }
}

// The solution file keeps the basis: its MF, its frame and its tallies; a file cut inside
// them is refused.
TEST(SkyBasis, SurvivesTheSolutionFile) {
  const sc::Scene s = floor_and_box();
  const sv::SkyBasis b = basis_of(1);
  const sv::Solution sol = solve(s, &b, sv::RefineMode::Uniform, 1 << 12);
  const std::string path = (std::filesystem::path(::testing::TempDir()) / "basis.sol").string();
  sv::write_solution(sol, path);
  const sv::Solution back = sv::read_solution(path);
  ASSERT_TRUE(back.basis);
  EXPECT_EQ(back.basis->patches.mf(), 1);
  EXPECT_EQ(back.basis->site.up, b.site.up);
  EXPECT_EQ(back.basis->site.north, b.site.north);
  EXPECT_TRUE(back.tallies == sol.tallies);
  const sv::Solution plain = solve(s, nullptr, sv::RefineMode::None, 1 << 10);
  sv::write_solution(plain, path);
  EXPECT_FALSE(sv::read_solution(path).basis);
}

// What a basis cannot serve: replicates, the element layout, a light that is not a sky's.
TEST(SkyBasis, RefusesWhatItCannotKeepApart) {
  const sc::Scene s = floor_and_box();
  const sc::RayCaster caster(s);
  const sv::SkyBasis b = basis_of(1);
  sv::SolveOptions o;
  o.basis = &b;
  sv::SolverSettings replicated;
  replicated.sequence = "sobol-owen";
  replicated.replicates = 4;
  o.refine.mode = sv::RefineMode::None;
  EXPECT_THROW(sv::Solver(s, caster, replicated, o), sv::SettingError);
  sv::SolverSettings element;
  element.layout = sv::Layout::Element;
  EXPECT_THROW(sv::Solver(s, caster, element, o), sv::SettingError);
  sc::SceneDescription d = qmcrad::test::floor_scene(2, 2, 0.5);
  sc::Light sun;
  sun.kind = sc::Light::Kind::Directional;
  sun.direction = {0, 0, -1};
  sun.irradiance = {100, 100, 100};
  d.light_sources = {qmcrad::test::sky(sc::Light::SkyModel::Uniform, 1000), sun};
  const sc::Scene lit(std::move(d));
  const sc::RayCaster lit_caster(lit);
  EXPECT_THROW(sv::ParticlePass(lit, lit_caster, nullptr, &b), std::invalid_argument);
}

namespace {

// The black room's glazed east window (x = 2, a portal), its walls grey, at a site in
// Berlin (z up, north +y): the room lit by light.
sc::Scene east_room(std::vector<sc::Light> lights) {
  sc::SceneDescription d = qmcrad::test::black_room(false, true, true, true, 0.8);
  d.materials[0].reflectance = {0.5, 0.5, 0.5};
  sc::Site site;
  site.latitude = 52.52;
  site.longitude = 13.405;
  site.time_zone = 1;
  site.up = {0, 0, 1};
  site.north = {0, 1, 0};
  d.site = site;
  d.light_sources = std::move(lights);
  return sc::Scene(std::move(d));
}

// 4 points of the room's work plane (0.85 m), facing up.
std::vector<sv::IrradiancePoint> work_plane() {
  std::vector<sv::IrradiancePoint> pts;
  for (const sc::Vec3& x : {sc::Vec3{1.2, 0.3, 0.85}, {0.0, -0.8, 0.85}, {-1.2, 0.9, 0.85}, {0.6, 1.5, 0.85}})
    pts.push_back({x, {0, 0, 1}});
  return pts;
}

// An hour's sky of the Perez model for the sun at altitude and azimuth and the irradiances.
sc::HourSky hour_of(double altitude, double azimuth, double dn, double dh) {
  sc::PerezInput in;
  in.illuminance = false;
  in.direct_normal = dn;
  in.diffuse_horizontal = dh;
  in.sun_zenith_deg = 90 - altitude;
  in.day_of_year = 100;
  const sc::PerezSky p = sc::perez_sky(in);
  sc::HourSky h;
  h.dark = false;
  h.altitude_deg = altitude;
  h.azimuth_deg = azimuth;
  h.perez = p.coefficients;
  h.diffuse_horizontal_illuminance = p.diffuse_horizontal_illuminance;
  h.direct_normal_illuminance = p.direct_normal_illuminance;
  return h;
}

}  // namespace

// One hour from the coefficients equals its point-in-time solve: the room's work plane
// under an hour's Perez sky (its sun left out: the sky and its ground), solved as the
// scene's [sky] (the reference) and as sum_k L_k (direct_k + indirect_k) of the unit sky's
// coefficients, L_k the sky's mean over patch k. The two differ by the patches'
// discretisation (a patch's light is uniform over it) and by the two runs' noise. The
// direct part (the sky through the pane, sampled through the portal: little noise) shows
// the discretisation: measured within 3.7% at MF 1 (the clear sky's circumsolar region in
// the window), 0.22% at MF 4; tested to 5% and 0.5%. The whole, with the indirect light's
// noise of two runs of 2^19 paths and 16 samples a point: within 2.0% at MF 1 and 1.4% at
// MF 4 (noise: MF 4 is no closer); tested to 3% and 2%.
TEST(SkyBasis, AnHourFromTheCoefficientsIsItsPointInTimeSolve) {
  const std::vector<sv::IrradiancePoint> pts = work_plane();
  sv::RenderOptions o;
  o.spp = 16;
  o.threads = 2;
  const sc::Scene unit = sc::unit_sky_scene(east_room({}));
  const sc::RayCaster unit_caster(unit);
  for (const int mf : {1, 4}) {
    sv::SkyBasis b;
    b.patches = sc::SkyPatches(mf);
    b.site = *unit.site();
    const sv::Solution dc = solve(unit, &b, sv::RefineMode::Uniform, 1 << 19);
    const std::vector<sv::PointCoefficients> coeff = sv::coefficients_at(unit, unit_caster, dc, pts, o);
    for (const sc::HourSky& h : {hour_of(30, 110, 0, 150), hour_of(30, 110, 300, 150), hour_of(45, 150, 700, 100)}) {
      const sc::Scene ref = east_room({sc::hour_sky_light(h, *unit.site(), 0.2)});
      const sc::RayCaster caster(ref);
      const sv::Solution sol = solve(ref, nullptr, sv::RefineMode::Uniform, 1 << 19);
      const std::vector<sv::PointIrradiance> e = sv::irradiance_at(ref, caster, sol, pts, o);
      const std::vector<double> l = sc::patch_luminances(h, *unit.site(), 0.2, b.patches);
      for (std::size_t i = 0; i < pts.size(); ++i) {
        double got = 0, direct = 0;
        for (std::size_t k = 0; k < l.size(); ++k) {
          got += l[k] * (coeff[i].direct[k] + coeff[i].indirect[k]);
          direct += l[k] * coeff[i].direct[k];
        }
        const double want = sc::illuminance_lux(e[i].total());
        const double tolerance = mf == 1 ? 0.03 : 0.02, direct_tolerance = mf == 1 ? 0.05 : 0.005;
        EXPECT_NEAR(got / want, 1, tolerance)
            << "MF " << mf << ", direct normal " << h.direct_normal_illuminance << ", point " << i;
        EXPECT_NEAR(direct / sc::illuminance_lux(e[i].direct), 1, direct_tolerance)
            << "direct, MF " << mf << ", direct normal " << h.direct_normal_illuminance << ", point " << i;
      }
    }
  }
}

namespace {

// A year of Berlin in which every hour is dark but those given (the year's hour k: 0-based,
// with its direct normal and diffuse horizontal irradiances).
struct LitHour {
  std::size_t k;
  double dn, dh;
};
sc::Weather dark_year_but(const std::vector<LitHour>& lit) {
  sc::Weather w;
  w.site.latitude = 52.52;
  w.site.longitude = 13.405;
  w.site.time_zone = 1;
  const int days[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  for (int m = 1; m <= 12; ++m)
    for (int d = 1; d <= days[m - 1]; ++d)
      for (int h = 1; h <= 24; ++h) {
        sc::WeatherHour wh;
        wh.year = 2025;
        wh.month = m;
        wh.day = d;
        wh.hours = h - 0.5;
        wh.direct_normal_irradiance = 0.0;
        wh.diffuse_horizontal_irradiance = 0.0;
        w.hours.push_back(wh);
      }
  for (const LitHour& l : lit) {
    w.hours[l.k].direct_normal_irradiance = l.dn;
    w.hours[l.k].diffuse_horizontal_irradiance = l.dh;
  }
  return w;
}

}  // namespace

// A year's basis at Berlin: a sun at every node of its 5 x 9 grid (none below the
// horizon there), and the file keeps the grid and each node's sun.
TEST(SkyBasis, KeepsItsSunGridInTheSolutionFile) {
  const sc::Scene room = east_room({});
  const sv::SkyBasis b = sv::daylight_basis(*room.site(), 1, 5, 9);
  ASSERT_EQ(b.sun_grid.rows(), 5);
  ASSERT_EQ(b.suns.size(), 45u);
  const sc::Scene with_suns = sc::unit_sky_scene(room, nullptr, b.suns, b.sun_illuminance);
  const sv::Solution sol = solve(with_suns, &b, sv::RefineMode::None, 1 << 12);
  const std::string path = (std::filesystem::path(::testing::TempDir()) / "grid.sol").string();
  sv::write_solution(sol, path);
  const sv::Solution back = sv::read_solution(path);
  ASSERT_TRUE(back.basis);
  EXPECT_EQ(back.basis->sun_grid.asked_rows(), 5);
  EXPECT_EQ(back.basis->sun_grid.columns(), 9);
  EXPECT_EQ(back.basis->sun_grid.latitude(), room.site()->latitude);
  EXPECT_EQ(back.basis->sun_nodes, b.sun_nodes);
  EXPECT_EQ(back.basis->suns, b.suns);
  EXPECT_TRUE(back.tallies == sol.tallies);
  EXPECT_THROW(sv::daylight_basis(*room.site(), 1, 1, 9), std::invalid_argument);
}

// Hours of a year from the coefficients against their point-in-time solves, with the sun:
// the room's east window on 21 March 08:00-09:00 (the sun in the window: its patch on the
// floor), 21 June 12:00-13:00 (the sun high in the south: none through the window) and 10
// December 10:00-11:00 (low, glancing in), each the year's sky and sun as a scene's light
// (the reference, 2^19 paths) and from the year (2^21 paths: MF 1 sky patches, a 13 x 25
// sun-path grid, each hour's sun its cell's corners bilinearly). The sun's direct light is
// exact in both (a shadow test over its disc): within 0.2% (measured; the penumbra's
// samples), tested to 1%. Its reflections come from the corners' functions, noisy (each
// sun takes 1/S of half of the paths, half of those aimed at the window): per point within
// 4.4% (measured), tested to 6%; the grid's total within 1.1% (measured), tested to 2%.
TEST(SkyBasis, HoursOfAYearAreTheirPointInTimeSolves) {
  const std::vector<sv::IrradiancePoint> pts = work_plane();
  const std::vector<LitHour> lit = {{79 * 24 + 8, 600, 120}, {171 * 24 + 12, 700, 150}, {343 * 24 + 10, 300, 80}};
  const sc::Weather weather = dark_year_but(lit);
  const sc::Scene room = east_room({});
  const sc::Scene unit = sc::unit_sky_scene(room);
  const sc::RayCaster unit_caster(unit);
  const sv::SkyBasis b = sv::daylight_basis(*room.site(), 1, 13, 25);
  const sc::Scene with_suns = sc::unit_sky_scene(room, nullptr, b.suns, b.sun_illuminance);
  const sv::Solution dc = solve(with_suns, &b, sv::RefineMode::Uniform, 1 << 21);
  sv::AnnualOptions o;
  o.render.spp = 16;
  o.render.threads = 2;
  const sv::AnnualIlluminance year = sv::annual_illuminance(unit, unit_caster, dc, pts, weather, o);
  EXPECT_EQ(year.lit_hours, 3u);
  EXPECT_EQ(year.sun_hours, 3u);
  sc::Site site = weather.site;
  site.up = b.site.up;
  site.north = b.site.north;
  const std::vector<sc::HourSky> skies = sc::year_skies(weather);
  for (const LitHour& l : lit) {
    std::vector<sc::Light> lights = {sc::hour_sky_light(skies[l.k], site, 0.2)};
    if (const auto sun = sc::hour_sun_light(skies[l.k], site)) lights.push_back(*sun);
    const sc::Scene ref = east_room(lights);
    const sc::RayCaster caster(ref);
    const sv::Solution sol = solve(ref, nullptr, sv::RefineMode::Uniform, 1 << 19);
    const std::vector<sv::PointIrradiance> e = sv::irradiance_at(ref, caster, sol, pts, o.render);
    const std::vector<double> got = sv::hour_illuminance(year, l.k);
    double total = 0, want_total = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const double want = sc::illuminance_lux(e[i].total());
      EXPECT_NEAR(got[i] / want, 1, 0.06) << "hour " << l.k + 1 << ", point " << i << ": " << got[i] << " lx";
      total += got[i];
      want_total += want;
      const double sun = sc::illuminance_lux(e[i].direct - e[i].sky - e[i].ground);
      const double sun_got = static_cast<double>(year.direct_sun[i * sc::kHoursPerYear + l.k]);
      EXPECT_NEAR(sun_got, sun, 0.01 * sun + 1e-3) << "hour " << l.k + 1 << ", point " << i;
    }
    EXPECT_NEAR(total / want_total, 1, 0.02) << "hour " << l.k + 1;
  }
}

// The metrics on a year with known answers: point 0 at 300 lx in the occupied hours of
// every other day (183 of 365: DA 1830 / 3650, just at sDA's half) and dark otherwise,
// with 251 occupied hours of direct sun just above 1000 lx (just past ASE's 250); point 1
// at 299.9 lx throughout (DA 0) with 250 such hours (not past them). LM-83's schedule:
// 08:00-18:00, 3650 hours.
TEST(Annual, MetricsOfAKnownYear) {
  const sc::Weather w = dark_year_but({});
  sv::AnnualIlluminance y;
  y.points = 2;
  y.total.assign(2 * sc::kHoursPerYear, 0.0f);
  y.direct_sun.assign(2 * sc::kHoursPerYear, 0.0f);
  std::size_t sunny[2] = {0, 0};
  for (std::size_t h = 0; h < sc::kHoursPerYear; ++h) {
    const bool occupied = w.hours[h].hours >= 8 && w.hours[h].hours < 18;
    y.total[h] = occupied && (h / 24) % 2 == 0 ? 300.0f : 0.0f;
    y.total[sc::kHoursPerYear + h] = 299.9f;
    for (std::size_t i = 0; i < 2; ++i)
      if (occupied && sunny[i] < 251 - i) {
        y.direct_sun[i * sc::kHoursPerYear + h] = 1000.5f;
        ++sunny[i];
      }
  }
  const sv::AnnualMetrics m = sv::annual_metrics(y, w);
  EXPECT_EQ(m.occupied_hours, 3650u);
  ASSERT_EQ(m.points.size(), 2u);
  EXPECT_DOUBLE_EQ(m.points[0].da, 1830.0 / 3650);
  EXPECT_DOUBLE_EQ(m.points[1].da, 0);
  EXPECT_DOUBLE_EQ(m.sda, 0.5);
  EXPECT_DOUBLE_EQ(m.points[0].ase_hours, 251);
  EXPECT_DOUBLE_EQ(m.points[1].ase_hours, 250);
  EXPECT_DOUBLE_EQ(m.ase, 0.5);
  EXPECT_DOUBLE_EQ(m.points[0].udi_below, 1820.0 / 3650);
  EXPECT_DOUBLE_EQ(m.points[0].udi_useful, 1830.0 / 3650);
  EXPECT_DOUBLE_EQ(m.points[1].udi_useful, 1);
  EXPECT_NEAR(m.points[0].mean, 300.0 * 1830 / 3650, 1e-9);
  EXPECT_NEAR(m.points[1].mean, 299.9, 1e-4);  // a float's 299.9
  sv::AnnualThresholds strict;
  strict.sda_share = 0.51;
  EXPECT_DOUBLE_EQ(sv::annual_metrics(y, w, {}, strict).sda, 0);
  EXPECT_THROW(sv::annual_metrics(y, w, {20.0, 20.0}), std::invalid_argument);
}

// EN 17037 on a year with known answers: 5000 lit hours, the 4380 brightest (by their
// diffuse light: hours 620 to 4999) the daylight hours. In exactly half of them (2190)
// half of the 20 points reach 300 lx and 95% reach 100 lx: the minimum level, just. The
// 620 dimmer hours, at 1000 lx everywhere, do not count. One of those hours short of
// half: no level.
TEST(Annual, En17037OfAKnownYear) {
  const sc::Weather w = dark_year_but({});
  sv::AnnualIlluminance y;
  y.points = 20;
  y.total.assign(20 * sc::kHoursPerYear, 50.0f);
  y.direct_sun.assign(20 * sc::kHoursPerYear, 0.0f);
  y.diffuse_horizontal.assign(sc::kHoursPerYear, 0.0f);
  for (std::size_t h = 0; h < 5000; ++h) y.diffuse_horizontal[h] = 1000.0f + static_cast<float>(h);
  for (std::size_t i = 0; i < 20; ++i)
    for (std::size_t h = 0; h < 620 + 2190; ++h)
      y.total[i * sc::kHoursPerYear + h] = h < 620 ? 1000.0f : i < 10 ? 300.0f : i < 19 ? 100.0f : 50.0f;
  const sv::En17037 en = sv::annual_metrics(y, w).en17037;
  EXPECT_EQ(en.daylight_hours, 4380u);
  EXPECT_DOUBLE_EQ(en.target_share[0], 0.5);
  EXPECT_DOUBLE_EQ(en.minimum_share[0], 0.5);
  EXPECT_DOUBLE_EQ(en.target_share[1], 0);
  EXPECT_DOUBLE_EQ(en.minimum_share[1], 0);  // 10 points at 300: half, not 95%
  EXPECT_EQ(en.level, 1);
  y.total[9 * sc::kHoursPerYear + 620 + 2189] = 299.0f;
  EXPECT_EQ(sv::annual_metrics(y, w).en17037.level, 0);
}

// LM-83's blinds on a known year: an area of 100 points, 2 of them in direct sun above
// 1000 lx in hour 10 (2%: not more than LM-83's 2%, open) and 3 in hour 11 (closed), a
// second area of 1 point sunny in hour 12 (closed there alone). The closed hours take the
// closed year's light, the others the open one's; the direct sun stays the open one's.
TEST(Annual, BlindsCloseWhereLm83Says) {
  auto year = [](float lux) {
    sv::AnnualIlluminance y;
    y.points = 101;
    y.total.assign(101 * sc::kHoursPerYear, lux);
    y.direct_sun.assign(101 * sc::kHoursPerYear, 0.0f);
    return y;
  };
  sv::AnnualIlluminance open = year(2000.0f);
  const sv::AnnualIlluminance closed = year(400.0f);
  for (std::size_t i = 0; i < 2; ++i) open.direct_sun[i * sc::kHoursPerYear + 10] = 1000.5f;
  for (std::size_t i = 0; i < 3; ++i) open.direct_sun[i * sc::kHoursPerYear + 11] = 1000.5f;
  open.direct_sun[100 * sc::kHoursPerYear + 12] = 5000.0f;
  const std::vector<sv::PointRange> areas = {{0, 100}, {100, 1}};
  const sv::AnnualIlluminance b = sv::with_blinds(open, closed, areas);
  for (const std::size_t i : {std::size_t{0}, std::size_t{50}, std::size_t{99}}) {
    EXPECT_EQ(b.total[i * sc::kHoursPerYear + 10], 2000.0f) << i;
    EXPECT_EQ(b.total[i * sc::kHoursPerYear + 11], 400.0f) << i;
    EXPECT_EQ(b.closed[i * sc::kHoursPerYear + 11], 1) << i;
    EXPECT_EQ(b.total[i * sc::kHoursPerYear + 12], 2000.0f) << i;
  }
  EXPECT_EQ(b.total[100 * sc::kHoursPerYear + 11], 2000.0f);
  EXPECT_EQ(b.total[100 * sc::kHoursPerYear + 12], 400.0f);
  EXPECT_EQ(b.direct_sun, open.direct_sun);
  sv::BlindsRule strict;
  strict.share = 0.01;  // 2 of 100 is more than 1%
  EXPECT_EQ(sv::with_blinds(open, closed, areas, strict).total[10], 400.0f);
  const std::vector<sv::PointRange> beyond = {{50, 60}};
  EXPECT_THROW(sv::with_blinds(open, closed, beyond), std::invalid_argument);
}
