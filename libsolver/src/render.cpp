// The gather pass's two entry points (render.hpp): an image through a camera, and the
// irradiance at points. The estimators are gather/estimator.cpp's, the image's sampling
// (rounds, neighbour reuse) gather/adaptive_image.cpp's, what is read of the solution
// gather/solution_lookup.cpp's; the options' checks and names render_options.cpp's.

#include "qmcrad/solver/render.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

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

std::vector<PointIrradiance> irradiance_at(const scene::Scene& s, const scene::RayCaster& caster, const Solution& solution,
                                           std::span<const IrradiancePoint> points, const RenderOptions& options) {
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
  const detail::Estimator estimator(s, caster, solution, o);
  std::vector<PointIrradiance> out(points.size());
  const unsigned threads = std::max(1u, o.threads);
  std::atomic<std::size_t> next{0};
  detail::run_threads(threads, [&](unsigned) {
    detail::Scratch scratch;
    detail::Counters c;
    for (std::size_t i; (i = next.fetch_add(1)) < points.size();) {
      const Vec3 n = (1 / scene::length(points[i].n)) * points[i].n;
      out[i] = estimator.irradiance(i, points[i].x, n, scratch, c);
      if (o.progress) o.progress->pixels.fetch_add(1, std::memory_order_relaxed);
    }
  });
  return out;
}

}  // namespace qmcrad::solver
