#pragma once
// The ray-casting ceiling the benchmarks compare against: plain Embree closest hits
// (rtcIntersect1 on the RayCaster's own BVH, nothing else per ray) for incoherent rays,
// cosine-distributed from area-sampled surface points, generated beforehand so that only
// the casts are timed; on any number of threads, each casting its share.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <span>
#include <thread>
#include <vector>

#include <embree3/rtcore.h>

#include "qmcrad/scene/ray_caster.hpp"

namespace qmcrad::bench {

namespace sc = qmcrad::scene;

inline double seconds(const std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// n rays as the particle pass casts them in a closed furnace (start points uniform by
/// area, cosine-distributed directions, moved off the surface by spawn()).
inline std::vector<sc::Ray> ceiling_rays(const sc::Scene& s, const sc::RayCaster& caster, std::size_t n) {
  std::vector<double> cdf;
  double sum = 0;
  for (double a : s.area()) cdf.push_back(sum += a);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<sc::Ray> rays;
  rays.reserve(n);
  while (rays.size() < n) {
    const auto t = static_cast<std::size_t>(std::lower_bound(cdf.begin(), cdf.end(), u(rng) * sum) - cdf.begin());
    if (t >= s.triangle_count() || s.area()[t] == 0) continue;
    double a = u(rng), b = u(rng);
    if (a + b > 1) a = 1 - a, b = 1 - b;
    const sc::Vec3 p = s.vertex(t, 0) + a * (s.vertex(t, 1) - s.vertex(t, 0)) + b * (s.vertex(t, 2) - s.vertex(t, 0));
    const sc::Vec3 nrm = s.normal()[t];
    const sc::Vec3 h = std::abs(nrm.x) > 0.5 ? sc::Vec3{0, 1, 0} : sc::Vec3{1, 0, 0};
    const sc::Vec3 tt = (1 / sc::length(sc::cross(h, nrm))) * sc::cross(h, nrm), bb = sc::cross(nrm, tt);
    const double u1 = u(rng), phi = 6.283185307179586 * u(rng);
    const sc::Vec3 d = (std::sqrt(u1) * std::cos(phi)) * tt + (std::sqrt(u1) * std::sin(phi)) * bb + std::sqrt(1 - u1) * nrm;
    rays.push_back(caster.spawn(p, nrm, d));
  }
  return rays;
}

/// Plain Embree's closest-hit rate for rays on threads threads: rtcIntersect1 per ray (or,
/// stream > 0, rtcIntersect1M on streams of that many), the rays converted beforehand.
inline double ceiling_rays_per_second(const sc::RayCaster& caster, const std::vector<sc::Ray>& rays, unsigned threads = 1,
                                      std::size_t stream = 0) {
  const sc::Vec3 c = caster.centre();
  std::vector<RTCRayHit> work(rays.size());
  for (std::size_t k = 0; k < rays.size(); ++k) {
    RTCRayHit& e = work[k];
    e = RTCRayHit{};
    const sc::Vec3 o = rays[k].origin - c;
    e.ray.org_x = static_cast<float>(o.x);
    e.ray.org_y = static_cast<float>(o.y);
    e.ray.org_z = static_cast<float>(o.z);
    e.ray.dir_x = static_cast<float>(rays[k].direction.x);
    e.ray.dir_y = static_cast<float>(rays[k].direction.y);
    e.ray.dir_z = static_cast<float>(rays[k].direction.z);
    e.ray.tnear = 0;
    e.ray.tfar = std::numeric_limits<float>::infinity();
    e.ray.mask = 0xFFFFFFFFu;
    e.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  }
  auto* scene = static_cast<RTCScene>(caster.embree_scene());
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<std::thread> pool;
  for (unsigned id = 0; id < threads; ++id)
    pool.emplace_back([&, id] {
      RTCIntersectContext context;
      rtcInitIntersectContext(&context);
      // Each thread its own contiguous share: interleaved rays would share cache lines
      // (a RTCRayHit is 80 bytes) that both threads write, and slow the ceiling.
      const std::size_t lo = work.size() * id / threads, hi = work.size() * (id + 1) / threads;
      if (stream) {
        for (std::size_t k = lo; k < hi; k += stream)
          rtcIntersect1M(scene, &context, work.data() + k, static_cast<unsigned>(std::min<std::size_t>(stream, hi - k)),
                         sizeof(RTCRayHit));
        return;
      }
      for (std::size_t k = lo; k < hi; ++k) rtcIntersect1(scene, &context, &work[k]);
    });
  for (auto& t : pool) t.join();
  return static_cast<double>(rays.size()) / seconds(t0);
}

/// The same rays through RayCaster::intersect (validation, the double-precision hit, the
/// edge rule): what any caller of the library pays per ray. batch 0: one ray a call, the
/// threads' rays interleaved; otherwise the span call on batches of that many (the
/// particle pass's: 64), each thread its own contiguous share, as the ceiling's.
inline double caster_rays_per_second(const sc::RayCaster& caster, const std::vector<sc::Ray>& rays, unsigned threads = 1,
                                     std::size_t batch = 0) {
  std::vector<std::uint64_t> hits(threads);  // what the casts found: the calls are kept
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<std::thread> pool;
  for (unsigned id = 0; id < threads; ++id)
    pool.emplace_back([&, id] {
      std::uint64_t found = 0;
      if (batch == 0) {
        for (std::size_t k = id; k < rays.size(); k += threads) found += caster.intersect(rays[k]).hit();
      } else {
        std::vector<sc::Hit> out(batch);
        const std::size_t lo = rays.size() * id / threads, hi = rays.size() * (id + 1) / threads;
        for (std::size_t k = lo; k < hi; k += batch) {
          const std::size_t n = std::min(batch, hi - k);
          caster.intersect(std::span(rays.data() + k, n), std::span(out.data(), n));
          for (std::size_t j = 0; j < n; ++j) found += out[j].hit();
        }
      }
      hits[id] = found;
    });
  for (auto& t : pool) t.join();
  const double rate = static_cast<double>(rays.size()) / seconds(t0);
  volatile std::uint64_t sink = 0;
  for (const std::uint64_t h : hits) sink = sink + h;
  return rate;
}

}  // namespace qmcrad::bench
