#pragma once
// What the emitter tests share (over the internal emitter interface).

#include <cstddef>
#include <random>

#include "qmcrad/scene/scene.hpp"

#include "../../libsolver/src/emitters/emitters.hpp"  // internal: the emitter interface

namespace qmcrad::test {

/// The mean of cos L / pdf over `samples` pseudo-random samples of emitter k at x (normal
/// n): what Emitters::unoccluded gives exactly.
inline double mean_incident(const solver::detail::Emitters& e, std::size_t k, scene::Vec3 x, scene::Vec3 n, int samples) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u01(0, 1);
  const solver::detail::EmitterView v = e.view(k, x, n);
  double sum = 0;
  for (int i = 0; i < samples; ++i) {
    const solver::detail::Incident in = e.incident(v, x, u01(rng), u01(rng), 1e-9);
    if (!in.valid) continue;
    const double c = scene::dot(n, in.direction);
    if (c > 0) sum += c * in.radiance.sum() * in.inv_pdf;
  }
  return sum / samples;
}

}  // namespace qmcrad::test
