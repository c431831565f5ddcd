#pragma once
// The ray-casting ceiling the benchmarks compare against: Embree closest hits (through
// RayCaster::intersect) for incoherent rays, cosine-distributed from area-sampled surface
// points, generated beforehand so that only the casts are timed.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <vector>

#include "qmcrad/scene/ray_caster.hpp"

namespace qmcrad::bench {

namespace sc = qmcrad::scene;

inline double seconds(const std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

inline double ceiling_rays_per_second(const sc::Scene& s, const sc::RayCaster& caster, std::size_t n) {
  std::vector<double> cdf;
  double sum = 0;
  for (double a : s.area) cdf.push_back(sum += a);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<sc::Ray> rays;
  while (rays.size() < n) {
    const auto t = static_cast<std::size_t>(std::lower_bound(cdf.begin(), cdf.end(), u(rng) * sum) - cdf.begin());
    if (t >= s.triangle_count() || s.area[t] == 0) continue;
    double a = u(rng), b = u(rng);
    if (a + b > 1) a = 1 - a, b = 1 - b;
    const sc::Vec3 p = s.vertex(t, 0) + a * (s.vertex(t, 1) - s.vertex(t, 0)) + b * (s.vertex(t, 2) - s.vertex(t, 0));
    const sc::Vec3 nrm = s.normal[t];
    const sc::Vec3 h = std::abs(nrm.x) > 0.5 ? sc::Vec3{0, 1, 0} : sc::Vec3{1, 0, 0};
    const sc::Vec3 tt = (1 / sc::length(sc::cross(h, nrm))) * sc::cross(h, nrm), bb = sc::cross(nrm, tt);
    const double u1 = u(rng), phi = 6.283185307179586 * u(rng);
    const sc::Vec3 d = (std::sqrt(u1) * std::cos(phi)) * tt + (std::sqrt(u1) * std::sin(phi)) * bb + std::sqrt(1 - u1) * nrm;
    rays.push_back(caster.spawn(p, nrm, d));
  }
  std::vector<sc::Hit> hits(n);
  const auto t0 = std::chrono::steady_clock::now();
  caster.intersect(rays, hits);
  return static_cast<double>(n) / seconds(t0);
}


}  // namespace qmcrad::bench
