// A year of daylight at points, and its metrics (annual.hpp).

#include "qmcrad/solver/annual.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "parallel.hpp"

namespace qmcrad::solver {

namespace {

using scene::kHoursPerYear;

// The basis's suns that stand for an hour's sun (alt, az in degrees), and their weights
// (summing to 1): the corners of its cell of the basis's sun-path grid, bilinearly (those
// below the horizon left out, the others' weights scaled up to 1). Empty where none does.
std::vector<std::pair<std::size_t, double>> sun_weights(const SkyBasis& basis, double alt, double az) {
  std::vector<std::pair<std::size_t, double>> out;
  double sum = 0;
  for (const auto& [node, weight] : basis.sun_grid.weights(alt, az))
    if (weight > 0 && basis.sun_nodes[node] >= 0) {
      out.push_back({static_cast<std::size_t>(basis.sun_nodes[node]), weight});
      sum += weight;
    }
  for (auto& [j, weight] : out) weight /= sum;
  return out;
}

}  // namespace

AnnualIlluminance annual_illuminance(const scene::Scene& s, const scene::RayCaster& caster, const Solution& solution,
                                     std::span<const IrradiancePoint> points, const scene::Weather& weather,
                                     const AnnualOptions& options) {
  if (!solution.basis) throw std::invalid_argument("a year of daylight needs a daylight-coefficient solution (a sky basis)");
  if (weather.hours.size() != kHoursPerYear) throw std::invalid_argument("a weather file of a year of hours");
  const SkyBasis& basis = *solution.basis;
  if (!basis.suns.empty() && basis.sun_nodes.size() != basis.sun_grid.size())
    throw std::invalid_argument("a sky basis's suns must lie on its sun-path grid (daylight_basis)");
  // The weather's place and time zone in the scene's frame.
  scene::Site site = weather.site;
  site.up = basis.site.up;
  site.north = basis.site.north;
  std::size_t below = 0;
  const std::vector<scene::HourSky> skies = scene::year_skies(weather, &below);
  const std::vector<PointCoefficients> coeff = coefficients_at(s, caster, solution, points, options.render);
  std::vector<scene::Vec3> suns;
  std::vector<std::size_t> sun_of(kHoursPerYear, SIZE_MAX);
  for (std::size_t h = 0; h < kHoursPerYear; ++h)
    if (!skies[h].dark && skies[h].altitude_deg > 0 && skies[h].direct_normal_illuminance > 0) {
      sun_of[h] = suns.size();
      suns.push_back(scene::sky_direction(site, skies[h].altitude_deg, skies[h].azimuth_deg));
    }
  const std::vector<float> fraction =
      sun_fractions_at(s, caster, solution, points, suns, scene::Light{}.angular_radius, options.sun_samples,
                       options.render.threads);  // the sun's disc: a Light's own (scene::hour_sun_light's)
  const int samples = options.patch_samples > 0 ? options.patch_samples : std::max(2, 8 / basis.patches.mf());
  AnnualIlluminance out;
  out.points = points.size();
  out.total.assign(points.size() * kHoursPerYear, 0.0f);
  out.direct_sun.assign(points.size() * kHoursPerYear, 0.0f);
  out.sun_below = below;
  out.diffuse_horizontal.assign(kHoursPerYear, 0.0f);
  for (std::size_t h = 0; h < kHoursPerYear; ++h) {
    out.diffuse_horizontal[h] = skies[h].dark ? 0.0f : static_cast<float>(skies[h].diffuse_horizontal_illuminance);
    out.lit_hours += skies[h].dark ? 0u : 1u;
    out.sun_hours += sun_of[h] != SIZE_MAX ? 1u : 0u;
  }
  // The hours on the threads, each its own (its patch luminances, then every point's
  // entry of it): the sky's and ground's functions (the first sky_functions) direct and
  // reflected, the sun's reflections from the few functions that stand for it, and its
  // direct light.
  const std::size_t sky_functions = basis.patches.size() + 1;
  const scene::PatchSamples directions = scene::patch_samples(site, basis.patches, samples);
  std::atomic<std::size_t> next{0};
  detail::run_threads(std::max(1u, options.render.threads), [&](unsigned) {
    std::vector<std::pair<std::size_t, double>> sun_light;  // (function, its light)
    for (std::size_t h; (h = next.fetch_add(1)) < kHoursPerYear;) {
      const scene::HourSky& hour = skies[h];
      if (hour.dark) continue;
      const std::vector<double> l = scene::patch_luminances(hour, site, options.ground_reflectance, basis.patches, directions);
      // The sun's reflected light: the basis's nearest suns (or, with none, a uniform
      // light over the patch that holds it).
      sun_light.clear();
      const double e_dn = sun_of[h] != SIZE_MAX ? hour.direct_normal_illuminance : 0.0;
      if (sun_of[h] != SIZE_MAX)
        for (const auto& [j, weight] : sun_weights(basis, hour.altitude_deg, hour.azimuth_deg))
          sun_light.push_back({basis.sun_function(j), weight * e_dn / basis.sun_illuminance});  // its functions' light
      if (sun_of[h] != SIZE_MAX && sun_light.empty()) {
        const int p = basis.patches.patch_of(hour.altitude_deg, hour.azimuth_deg);
        sun_light.push_back({static_cast<std::size_t>(p) + 1, e_dn / basis.patches.solid_angle(p)});
      }
      for (std::size_t i = 0; i < points.size(); ++i) {
        const PointCoefficients& c = coeff[i];
        double e = 0;
        for (std::size_t k = 0; k < sky_functions; ++k) e += l[k] * (c.direct[k] + c.indirect[k]);
        for (const auto& [k, light] : sun_light) e += light * c.indirect[k];
        const double sun = sun_of[h] == SIZE_MAX ? 0.0 : e_dn * static_cast<double>(fraction[i * suns.size() + sun_of[h]]);
        out.total[i * kHoursPerYear + h] = static_cast<float>(e + sun);
        out.direct_sun[i * kHoursPerYear + h] = static_cast<float>(sun);
      }
    }
  });
  return out;
}

std::vector<double> hour_illuminance(const AnnualIlluminance& year, std::size_t hour) {
  if (hour >= kHoursPerYear) throw std::invalid_argument("hour " + std::to_string(hour + 1) + " is not 1 to 8760");
  std::vector<double> out(year.points);
  for (std::size_t i = 0; i < year.points; ++i) out[i] = static_cast<double>(year.total[i * kHoursPerYear + hour]);
  return out;
}

namespace {

// EN 17037's daylight provision (annual.hpp's En17037) of a year's points.
En17037 en17037(const AnnualIlluminance& year) {
  En17037 out;
  if (year.points == 0 || year.diffuse_horizontal.size() != kHoursPerYear) return out;
  std::vector<std::size_t> hours;
  for (std::size_t h = 0; h < kHoursPerYear; ++h)
    if (year.diffuse_horizontal[h] > 0) hours.push_back(h);
  // The 4380 brightest by their diffuse horizontal light (ties in the hours' order).
  std::stable_sort(hours.begin(), hours.end(),
                   [&](std::size_t a, std::size_t b) { return year.diffuse_horizontal[a] > year.diffuse_horizontal[b]; });
  hours.resize(std::min<std::size_t>(hours.size(), kHoursPerYear / 2));
  out.daylight_hours = hours.size();
  if (hours.empty()) return out;
  const double n = static_cast<double>(year.points);
  std::array<std::size_t, 3> target{}, minimum{};
  std::vector<double> e(year.points);
  for (const std::size_t h : hours) {
    for (std::size_t i = 0; i < year.points; ++i) e[i] = static_cast<double>(year.total[i * kHoursPerYear + h]);
    for (std::size_t l = 0; l < 3; ++l) {
      const auto at = [&](double level) {
        return static_cast<double>(std::count_if(e.begin(), e.end(), [&](double v) { return v >= level; })) / n;
      };
      target[l] += at(En17037::kTarget[l]) >= 0.5 ? 1u : 0u;
      minimum[l] += at(En17037::kMinimum[l]) >= 0.95 ? 1u : 0u;
    }
  }
  for (std::size_t l = 0; l < 3; ++l) {
    out.target_share[l] = static_cast<double>(target[l]) / static_cast<double>(hours.size());
    out.minimum_share[l] = static_cast<double>(minimum[l]) / static_cast<double>(hours.size());
    if (out.target_share[l] >= 0.5 && out.minimum_share[l] >= 0.5 && out.level == static_cast<int>(l))
      out.level = static_cast<int>(l) + 1;
  }
  return out;
}

}  // namespace

AnnualMetrics annual_metrics(const AnnualIlluminance& year, const scene::Weather& weather, const Schedule& schedule,
                             const AnnualThresholds& t) {
  std::vector<std::size_t> occupied;
  for (std::size_t h = 0; h < weather.hours.size() && h < kHoursPerYear; ++h)
    if (weather.hours[h].hours >= schedule.from && weather.hours[h].hours < schedule.to) occupied.push_back(h);
  if (occupied.empty())
    throw std::invalid_argument("the schedule " + std::to_string(schedule.from) + " to " + std::to_string(schedule.to) +
                                " holds no hour of the year");
  AnnualMetrics m;
  m.occupied_hours = occupied.size();
  const double n = static_cast<double>(occupied.size());
  for (std::size_t i = 0; i < year.points; ++i) {
    PointMetrics p;
    std::size_t at_level = 0, sunny = 0, below = 0, above = 0;
    double sum = 0;
    for (const std::size_t h : occupied) {
      const double e = static_cast<double>(year.total[i * kHoursPerYear + h]);
      at_level += e >= t.da ? 1u : 0u;
      sunny += static_cast<double>(year.direct_sun[i * kHoursPerYear + h]) > t.ase ? 1u : 0u;
      below += e < t.udi_low ? 1u : 0u;
      above += e > t.udi_high ? 1u : 0u;
      sum += e;
      p.closed_hours += !year.closed.empty() && year.closed[i * kHoursPerYear + h] ? 1 : 0;
    }
    p.da = static_cast<double>(at_level) / n;
    p.ase_hours = static_cast<double>(sunny);
    p.udi_below = static_cast<double>(below) / n;
    p.udi_above = static_cast<double>(above) / n;
    p.udi_useful = 1 - p.udi_below - p.udi_above;
    p.mean = sum / n;
    m.sda += p.da >= t.sda_share ? 1 : 0;
    m.ase += p.ase_hours > t.ase_hours ? 1 : 0;
    m.udi_below += p.udi_below;
    m.udi_useful += p.udi_useful;
    m.udi_above += p.udi_above;
    m.mean += p.mean;
    m.closed_hours += p.closed_hours;
    m.points.push_back(p);
  }
  m.en17037 = en17037(year);
  if (year.points) {
    const double k = 1.0 / static_cast<double>(year.points);
    m.sda *= k;
    m.ase *= k;
    m.udi_below *= k;
    m.udi_useful *= k;
    m.udi_above *= k;
    m.mean *= k;
    m.closed_hours *= k;
  }
  return m;
}

AnnualIlluminance with_blinds(const AnnualIlluminance& open, const AnnualIlluminance& closed, std::span<const PointRange> areas,
                              const BlindsRule& rule) {
  if (open.points != closed.points || open.total.size() != closed.total.size() || open.direct_sun.size() != open.total.size() ||
      open.total.size() != open.points * kHoursPerYear)
    throw std::invalid_argument("blinds: the open and closed years are of other points");
  AnnualIlluminance out = open;
  out.closed.assign(open.total.size(), 0);
  for (const PointRange& a : areas) {
    if (a.first + a.count > open.points || a.count == 0)
      throw std::invalid_argument("blinds: an area of points " + std::to_string(a.first) + " to " +
                                  std::to_string(a.first + a.count) + " of " + std::to_string(open.points));
    for (std::size_t h = 0; h < kHoursPerYear; ++h) {
      std::size_t sunny = 0;
      for (std::size_t i = a.first; i < a.first + a.count; ++i)
        sunny += static_cast<double>(open.direct_sun[i * kHoursPerYear + h]) > rule.level ? 1u : 0u;
      if (!(static_cast<double>(sunny) > rule.share * static_cast<double>(a.count))) continue;
      for (std::size_t i = a.first; i < a.first + a.count; ++i) {
        out.total[i * kHoursPerYear + h] = closed.total[i * kHoursPerYear + h];
        out.closed[i * kHoursPerYear + h] = 1;
      }
    }
  }
  return out;
}

}  // namespace qmcrad::solver
