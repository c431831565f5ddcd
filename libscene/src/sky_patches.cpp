// The sky in patches and a year of skies (sky_patches.hpp).

#include "qmcrad/scene/sky_patches.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "qmcrad/scene/photometry.hpp"
#include "qmcrad/scene/sky.hpp"

#include "text.hpp"

namespace qmcrad::scene {

namespace {

using std::numbers::pi;
constexpr double kDeg = pi / 180;
constexpr int kTregenzaRows[7] = {30, 30, 24, 24, 18, 12, 6};

}  // namespace

SkyPatches::SkyPatches(int mf) : mf_(mf) {
  if (mf < 1 || mf > 16) throw std::invalid_argument("sky patches: MF " + std::to_string(mf) + " is not 1 to 16");
  alpha_ = (pi / 2) / (7 * mf + 0.5);
  for (int r = 0; r < 7 * mf; ++r) per_row_.push_back(mf * kTregenzaRows[r / mf]);
  per_row_.push_back(1);
  first_.push_back(0);
  for (const int n : per_row_) first_.push_back(first_.back() + static_cast<std::size_t>(n));
}

int SkyPatches::patch_of(double altitude_deg, double azimuth_deg) const {
  if (!(altitude_deg >= 0)) return -1;
  const int rows = static_cast<int>(per_row_.size());
  const int r = std::min(static_cast<int>(altitude_deg * kDeg / alpha_), rows - 1);
  const int n = per_row_[static_cast<std::size_t>(r)];
  double az = std::fmod(azimuth_deg, 360.0);
  if (az < 0) az += 360;
  // Patch j spans [j - 1/2, j + 1/2) of the row's steps: the first is centred on north.
  int j = static_cast<int>(std::floor(az / (360.0 / n) + 0.5));
  if (j >= n) j -= n;
  return static_cast<int>(first_[static_cast<std::size_t>(r)]) + j;
}

SkyPatches::Bounds SkyPatches::bounds(int p) const {
  const auto up = std::upper_bound(first_.begin(), first_.end(), static_cast<std::size_t>(p));
  const std::size_t r = static_cast<std::size_t>(up - first_.begin()) - 1;
  const double row = static_cast<double>(r);
  const double lo = row * alpha_ / kDeg, hi = r + 1 == per_row_.size() ? 90.0 : (row + 1) * alpha_ / kDeg;
  if (r + 1 == per_row_.size()) return {lo, hi, 0, 360};
  const double step = 360.0 / per_row_[r], j = static_cast<double>(static_cast<std::size_t>(p) - first_[r]);
  return {lo, hi, (j - 0.5) * step, (j + 0.5) * step};
}

void SkyPatches::centre(int p, double& altitude_deg, double& azimuth_deg) const {
  const Bounds b = bounds(p);
  if (b.alt_hi == 90.0) {
    altitude_deg = 90;
    azimuth_deg = 0;
    return;
  }
  altitude_deg = (b.alt_lo + b.alt_hi) / 2;
  azimuth_deg = std::fmod((b.az_lo + b.az_hi) / 2 + 360, 360.0);
}

double SkyPatches::solid_angle(int p) const {
  const Bounds b = bounds(p);
  return (b.az_hi - b.az_lo) * kDeg * (std::sin(b.alt_hi * kDeg) - std::sin(b.alt_lo * kDeg));
}

double SkyPatches::cosine_integral(int p) const {
  // cos Z = sin(altitude); dw = cos(alt) d(alt) d(az): the integral of sin cos is sin^2 / 2.
  const Bounds b = bounds(p);
  const double s1 = std::sin(b.alt_hi * kDeg), s0 = std::sin(b.alt_lo * kDeg);
  return (b.az_hi - b.az_lo) * kDeg * (s1 * s1 - s0 * s0) / 2;
}

std::vector<HourSky> year_skies(const Weather& weather, std::size_t* sun_below) {
  std::vector<HourSky> out(weather.hours.size());
  std::size_t below = 0;
  for (std::size_t k = 0; k < weather.hours.size(); ++k) {
    const WeatherHour& h = weather.hours[k];
    HourSky& s = out[k];
    // The sun at the hour's time of the row's year (a typical year's months come from
    // several), or of 2025 (a year without a leap day) where the file gives none.
    const int year = h.year > 0 ? h.year : 2025;
    const SunPosition sun = sun_position(weather.site, {year, h.month, h.day, h.hours});
    s.altitude_deg = sun.altitude_deg;
    s.azimuth_deg = sun.azimuth_deg;
    const bool lux = !h.diffuse_horizontal_irradiance;
    const double diffuse = lux ? *h.diffuse_horizontal_illuminance : *h.diffuse_horizontal_irradiance;
    double direct = lux ? *h.direct_normal_illuminance : *h.direct_normal_irradiance;
    if (!(diffuse > 0)) continue;  // dark: no sky (whatever the direct value says)
    if (sun.altitude_deg <= 0 && direct > 0) {
      ++below;
      direct = 0;
    }
    PerezInput in;
    in.illuminance = lux;
    in.diffuse_horizontal = diffuse;
    in.direct_normal = direct;
    in.sun_zenith_deg = std::min(90.0, 90 - sun.altitude_deg);
    in.day_of_year = day_of_year_no_leap(h.month, h.day);
    const PerezSky p = perez_sky(in);
    s.dark = false;
    s.perez = p.coefficients;
    s.diffuse_horizontal_illuminance = p.diffuse_horizontal_illuminance;
    s.direct_normal_illuminance = sun.altitude_deg > 0 ? p.direct_normal_illuminance : 0;
  }
  if (sun_below) *sun_below = below;
  return out;
}

Light hour_sky_light(const HourSky& hour, const Site& site, double ground_reflectance) {
  Light l;
  l.kind = Light::Kind::Sky;
  l.name = "sky";
  l.sky_model = Light::SkyModel::Perez;
  l.perez = hour.perez;
  l.direction = site.up;
  l.sun = sky_direction(site, std::max(0.0, hour.altitude_deg), hour.azimuth_deg);
  l.irradiance = (hour.diffuse_horizontal_illuminance / kLuminousEfficacy) * Color{1, 1, 1};
  const double sun_h =
      hour.altitude_deg > 0 ? hour.direct_normal_illuminance * std::sin(hour.altitude_deg * kDeg) / kLuminousEfficacy : 0.0;
  l.ground = (ground_reflectance / pi) * (l.irradiance + sun_h * Color{1, 1, 1});
  return l;
}

std::optional<Light> hour_sun_light(const HourSky& hour, const Site& site) {
  if (hour.dark || !(hour.altitude_deg > 0) || !(hour.direct_normal_illuminance > 0)) return std::nullopt;
  Light s;
  s.kind = Light::Kind::Sun;
  s.name = "sun";
  s.direction = -1.0 * sky_direction(site, hour.altitude_deg, hour.azimuth_deg);
  s.irradiance = (hour.direct_normal_illuminance / kLuminousEfficacy) * Color{1, 1, 1};
  return s;
}

Scene unit_sky_scene(const Scene& scene, std::size_t* left_out, const std::vector<Vec3>& suns, double sun_lx) {
  if (!scene.site())
    throw std::invalid_argument("daylight coefficients need the scene's [site]: its up and north place the sky's patches");
  SceneDescription d = scene.description();
  std::size_t dropped = d.light_sources.size();
  for (Material& m : d.materials) {
    if (m.emits() || m.emission_map) ++dropped;
    m.emission = {};
    m.emission_map = std::nullopt;
  }
  Light sky;
  sky.kind = Light::Kind::Sky;
  sky.name = "sky";
  sky.sky_model = Light::SkyModel::Uniform;
  sky.direction = scene.site()->up;
  const double radiance = kUnitSkyLuminance / kLuminousEfficacy;  // W/(sr m^2) of white
  sky.irradiance = (pi * radiance) * Color{1, 1, 1};
  sky.ground = radiance * Color{1, 1, 1};
  d.light_sources = {sky};
  for (std::size_t j = 0; j < suns.size(); ++j) {
    Light sun;
    sun.kind = Light::Kind::Sun;
    sun.name = "sun " + std::to_string(j);
    sun.direction = -1.0 * suns[j];
    sun.irradiance = (sun_lx / kLuminousEfficacy) * Color{1, 1, 1};  // on a plane facing it
    d.light_sources.push_back(sun);
  }
  if (left_out) *left_out = dropped;
  return Scene(std::move(d));
}

SunPathGrid::SunPathGrid(int r, int c, double lat) : asked_rows_(r), columns_(c), latitude_(lat) {
  if (r < 2 || c < 2 || r > 1000 || c > 1000)
    throw std::invalid_argument("a sun-path grid of " + std::to_string(r) + " x " + std::to_string(c) +
                                " (2 to 1000 rows and columns)");
  // At a pole the hour angle is undefined (every azimuth is south or north).
  if (!(std::abs(lat) <= 89.9))
    throw std::invalid_argument("a sun-path grid at latitude " + detail::format_number(lat) + " (within 89.9)");
  for (int k = 0; k < r; ++k) declinations_.push_back(-kMaxDeclination + 2 * kMaxDeclination * k / (r - 1));
  // Polar days begin where the midnight sun stands kLowestAltitude high, |latitude| +
  // declination - 90 (towards the site's pole), polar nights where the noon sun does,
  // 90 - |latitude| + declination (away from it).
  const double pole = lat < 0 ? -1 : 1;
  for (const double d : {pole * (90 + kLowestAltitude - std::abs(lat)), pole * (std::abs(lat) - 90 + kLowestAltitude)})
    if (std::abs(d) < kMaxDeclination)
      if (std::none_of(declinations_.begin(), declinations_.end(), [&](double x) { return std::abs(x - d) < 1e-9; }))
        declinations_.push_back(d);
  std::sort(declinations_.begin(), declinations_.end());
}

namespace {

// The hour angle (radians, in [0, pi]) at which a sun of declination delta stands
// SunPathGrid::kLowestAltitude above the horizon at latitude phi (radians): 0 where it
// never does (a polar night), pi where it never sets lower.
double omega_0(double phi, double delta) {
  const double c =
      (std::sin(SunPathGrid::kLowestAltitude * kDeg) - std::sin(phi) * std::sin(delta)) / (std::cos(phi) * std::cos(delta));
  return std::acos(std::clamp(c, -1.0, 1.0));
}

}  // namespace

bool SunPathGrid::node(int r, int c, double& altitude_deg, double& azimuth_deg) const {
  const double phi = latitude_ * kDeg;
  const double delta = declinations_[static_cast<std::size_t>(r)] * kDeg;
  const double omega = (-1 + 2.0 * c / (columns_ - 1)) * omega_0(phi, delta);
  // The sun in east, north and up: east -cos(delta) sin(omega), north sin(delta) cos(phi) -
  // cos(delta) cos(omega) sin(phi), up sin(delta) sin(phi) + cos(delta) cos(omega) cos(phi).
  const double e = -std::cos(delta) * std::sin(omega);
  const double n = std::sin(delta) * std::cos(phi) - std::cos(delta) * std::cos(omega) * std::sin(phi);
  const double u = std::sin(delta) * std::sin(phi) + std::cos(delta) * std::cos(omega) * std::cos(phi);
  altitude_deg = std::asin(std::clamp(u, -1.0, 1.0)) / kDeg;
  azimuth_deg = std::atan2(e, n) / kDeg;
  if (azimuth_deg < 0) azimuth_deg += 360;
  return altitude_deg > 0;
}

std::array<std::pair<std::size_t, double>, 4> SunPathGrid::weights(double altitude_deg, double azimuth_deg) const {
  const double phi = latitude_ * kDeg, alt = altitude_deg * kDeg, az = azimuth_deg * kDeg;
  const double e = std::cos(alt) * std::sin(az), n = std::cos(alt) * std::cos(az), u = std::sin(alt);
  // The inverse of node()'s: sin(delta) = n cos(phi) + u sin(phi), and omega from
  // cos(delta) sin(omega) = -e, cos(delta) cos(omega) = u cos(phi) - n sin(phi).
  const double delta = std::asin(std::clamp(n * std::cos(phi) + u * std::sin(phi), -1.0, 1.0));
  const double omega = std::atan2(-e, u * std::cos(phi) - n * std::sin(phi));
  const double w0 = omega_0(phi, delta);
  const double d = std::clamp(delta / kDeg, declinations_.front(), declinations_.back());
  const std::size_t r = std::min<std::size_t>(
      static_cast<std::size_t>(std::upper_bound(declinations_.begin(), declinations_.end(), d) - declinations_.begin()) - 1,
      declinations_.size() - 2);
  const double fr = (d - declinations_[r]) / (declinations_[r + 1] - declinations_[r]);
  const double y = std::clamp(w0 > 0 ? (omega / w0 + 1) / 2 : 0.5, 0.0, 1.0) * (columns_ - 1);
  const int c = std::min(static_cast<int>(y), columns_ - 2);
  const double fc = y - c;
  const std::size_t at = r * static_cast<std::size_t>(columns_) + static_cast<std::size_t>(c);
  const std::size_t next = at + static_cast<std::size_t>(columns_);
  return {{{at, (1 - fr) * (1 - fc)}, {at + 1, (1 - fr) * fc}, {next, fr * (1 - fc)}, {next + 1, fr * fc}}};
}

PatchSamples patch_samples(const Site& site, const SkyPatches& patches, int samples) {
  PatchSamples out;
  out.samples = samples;
  out.directions.reserve(patches.size() * static_cast<std::size_t>(samples * samples));
  for (std::size_t p = 0; p < patches.size(); ++p) {
    const SkyPatches::Bounds b = patches.bounds(static_cast<int>(p));
    const double s0 = std::sin(b.alt_lo * kDeg), s1 = std::sin(b.alt_hi * kDeg);
    for (int i = 0; i < samples; ++i) {
      const double alt = std::asin(s0 + (s1 - s0) * (i + 0.5) / samples) / kDeg;  // equal solid angle rows
      for (int j = 0; j < samples; ++j)
        out.directions.push_back(sky_direction(site, alt, b.az_lo + (b.az_hi - b.az_lo) * (j + 0.5) / samples));
    }
  }
  return out;
}

std::vector<double> patch_luminances(const HourSky& hour, const Site& site, double ground_reflectance, const SkyPatches& patches,
                                     int samples) {
  return patch_luminances(hour, site, ground_reflectance, patches, patch_samples(site, patches, samples));
}

std::vector<double> patch_luminances(const HourSky& hour, const Site& site, double ground_reflectance, const SkyPatches& patches,
                                     const PatchSamples& directions) {
  std::vector<double> out(patches.size() + 1, 0.0);
  if (hour.dark) return out;
  const Light sky = hour_sky_light(hour, site, ground_reflectance);
  out[0] = illuminance_lux(sky.ground);  // lm / (m^2 sr) of white light: cd/m^2
  // L = E_dh shape / (the shape's integral times cos Z): the sky's own normalisation.
  const double scale = hour.diffuse_horizontal_illuminance / sky_shape_integral(sky, 64, 128);
  const std::size_t n = static_cast<std::size_t>(directions.samples * directions.samples);
  for (std::size_t p = 0; p < patches.size(); ++p) {
    double sum = 0;
    for (std::size_t k = 0; k < n; ++k) sum += sky_shape(sky, directions.directions[p * n + k]);
    out[p + 1] = scale * sum / static_cast<double>(n);
  }
  return out;
}

}  // namespace qmcrad::scene
