// The gather pass's two entry points (render.hpp): an image through a camera, and the
// irradiance at points. The estimators are gather/estimator.cpp's, the image's sampling
// (rounds, neighbour reuse) gather/adaptive_image.cpp's, what is read of the solution
// gather/solution_lookup.cpp's; the options' checks and names render_options.cpp's.

#include "qmcrad/solver/render.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "qmcrad/scene/photometry.hpp"

#include "gather/adaptive_image.hpp"
#include "gather/estimator.hpp"
#include "parallel.hpp"

namespace qmcrad::solver {

using scene::Vec3;

RenderedImage render(const scene::Scene& s, const scene::RayCaster& caster, const Solution& solution, const scene::Camera& camera,
                     const RenderOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  const RenderOptions o = checked_options(options, camera);
  const detail::Estimator estimator(s, caster, solution, o);
  detail::AdaptiveImage image(estimator, camera, o);
  image.first_pass();
  image.adaptive_rounds(t0);
  RenderedImage out = image.resolve();
  out.stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

namespace {

// irradiance_at's options with its defaults, the points checked.
RenderOptions point_options(const RenderOptions& options, std::span<const IrradiancePoint> points) {
  RenderOptions o = options;
  if (o.spp == 0) throw std::invalid_argument("spp (samples per point) must be at least 1");
  if (o.light_samples == 0) throw std::invalid_argument("light_samples must be at least 1");
  if (o.portal_samples == 0) o.portal_samples = kPortalSamplesAtPoints;
  if (o.portal_samples > 4096) throw std::invalid_argument("portal_samples must be at most 4096");
  if (o.sky_samples == 0) o.sky_samples = kSkySamplesAtPoints;
  if (o.sky_samples > 4096) throw std::invalid_argument("sky_samples must be at most 4096");
  o.max_spp = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double len = scene::length(points[i].n);
    if (!scene::is_finite(points[i].x) || !(len > 0) || !std::isfinite(len))
      throw std::invalid_argument("point " + std::to_string(i) + ": a finite position and a non-zero normal are needed");
  }
  return o;
}

// f(estimator, i, x, unit n, scratch, counters) for every point, on the options' threads.
template <class F>
void for_each_point(const detail::Estimator& estimator, std::span<const IrradiancePoint> points, const RenderOptions& o, F&& f) {
  std::atomic<std::size_t> next{0};
  detail::run_threads(std::max(1u, o.threads), [&](unsigned) {
    detail::Scratch scratch;
    detail::Counters c;
    for (std::size_t i; (i = next.fetch_add(1)) < points.size();) {
      const Vec3 n = (1 / scene::length(points[i].n)) * points[i].n;
      f(estimator, i, points[i].x, n, scratch, c);
      if (o.progress) o.progress->pixels.fetch_add(1, std::memory_order_relaxed);
    }
  });
}

}  // namespace

std::vector<PointIrradiance> irradiance_at(const scene::Scene& s, const scene::RayCaster& caster, const Solution& solution,
                                           std::span<const IrradiancePoint> points, const RenderOptions& options) {
  const RenderOptions o = point_options(options, points);
  const detail::Estimator estimator(s, caster, solution, o);
  std::vector<PointIrradiance> out(points.size());
  for_each_point(estimator, points, o,
                 [&](const detail::Estimator& e, std::size_t i, Vec3 x, Vec3 n, detail::Scratch& scratch, detail::Counters& c) {
                   out[i] = e.irradiance(i, x, n, scratch, c);
                 });
  return out;
}

std::vector<PointCoefficients> coefficients_at(const scene::Scene& s, const scene::RayCaster& caster, const Solution& solution,
                                               std::span<const IrradiancePoint> points, const RenderOptions& options) {
  if (!solution.basis) throw std::invalid_argument("daylight coefficients need a solution traced with a sky basis");
  if (solution.basis_reflected.size() != solution.basis->size() * solution.reflected.size())
    throw std::invalid_argument(
        "daylight coefficients need the basis's radiance (Solution::compute_radiance: a solution "
        "read from its file holds its tallies alone)");
  if (s.light_sources().size() != 1 || s.light_sources()[0].kind != scene::Light::Kind::Sky ||
      s.light_sources()[0].sky_model != scene::Light::SkyModel::Uniform)
    throw std::invalid_argument("daylight coefficients are gathered in the unit sky's scene (scene::unit_sky_scene)");
  const RenderOptions o = point_options(options, points);
  const detail::Estimator estimator(s, caster, solution, o);
  // Per cd/m^2: the unit sky's radiance, luma (its ground's is the same): E_h / pi.
  const double unit = scene::luma(s.light_sources()[0].irradiance) / std::numbers::pi;
  const std::size_t functions = solution.basis->size();
  std::vector<PointCoefficients> out(points.size());
  for_each_point(estimator, points, o,
                 [&](const detail::Estimator& e, std::size_t i, Vec3 x, Vec3 n, detail::Scratch& scratch, detail::Counters& c) {
                   PointCoefficients& p = out[i];
                   p.direct.assign(functions, 0.0);
                   p.indirect.assign(functions, 0.0);
                   e.coefficients(i, x, n, p.direct, p.indirect, scratch, c);
                   for (double& v : p.direct) v /= unit;
                   for (double& v : p.indirect) v /= unit;
                 });
  return out;
}

std::vector<float> sun_fractions_at(const scene::Scene& s, const scene::RayCaster& caster, const Solution& solution,
                                    std::span<const IrradiancePoint> points, std::span<const Vec3> suns, double angular_radius,
                                    std::uint32_t samples, unsigned threads) {
  if (samples == 0) throw std::invalid_argument("a sun's disc needs at least one sample");
  RenderOptions o;
  o.threads = threads;
  o = point_options(o, points);
  const detail::Estimator estimator(s, caster, solution, o);
  std::vector<float> out(points.size() * suns.size());
  for_each_point(estimator, points, o,
                 [&](const detail::Estimator& e, std::size_t i, Vec3 x, Vec3 n, detail::Scratch&, detail::Counters& c) {
                   for (std::size_t j = 0; j < suns.size(); ++j)
                     out[i * suns.size() + j] = static_cast<float>(e.sun_fraction(x, n, suns[j], angular_radius, samples, c));
                 });
  return out;
}

}  // namespace qmcrad::solver
