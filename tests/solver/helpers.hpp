#pragma once
// What the solver tests share: the committed scenes, a particle pass into a solution, and
// the furnace's known answers.

#include <cstdint>
#include <string>

#include "qmcrad/qmc/sequence.hpp"
#include "qmcrad/scene/import.hpp"
#include "qmcrad/scene/ray_caster.hpp"
#include "qmcrad/solver/particle.hpp"
#include "qmcrad/solver/solution.hpp"
#include "qmcrad/solver/walk.hpp"

namespace qmcrad::test {

inline scene::Scene data_scene(const std::string& name) {
  return scene::load_scene(std::string(QMCRAD_DATA) + "scenes/" + name + "/scene.toml").scene;
}

/// Paths [first, first + paths) of sequence kind (padded past its dimension limit) traced
/// into a fresh solution of s, radiance computed.
inline solver::Solution solve_range(const scene::Scene& s, qmc::SequenceKind kind, std::uint64_t first, std::uint64_t paths,
                                    std::uint32_t bounces, unsigned threads = 2,
                                    solver::Termination termination = solver::Termination::Truncated, std::uint64_t seed = 0) {
  const scene::RayCaster caster(s);
  const solver::ParticlePass pass(s, caster);
  const qmc::Sequence seq({.kind = kind,
                           .dims = solver::walk_dimensions(bounces, termination == solver::Termination::Discrete),
                           .seed = seed,
                           .points = first + paths,
                           .padding = qmc::Padding::ScrambledSobol});
  solver::Solution sol;
  sol.fingerprint = s.fingerprint();
  sol.total_power = pass.total_power();
  pass.trace(seq, {bounces, termination}, first, paths, threads, sol.tallies);
  sol.compute_radiance(s);
  return sol;
}

/// Paths [0, paths).
inline solver::Solution solve(const scene::Scene& s, qmc::SequenceKind kind, std::uint64_t paths, std::uint32_t bounces,
                              unsigned threads = 2, solver::Termination termination = solver::Termination::Truncated,
                              std::uint64_t seed = 0) {
  return solve_range(s, kind, 0, paths, bounces, threads, termination, seed);
}

/// Area-weighted mean radiance of the non-mirror triangles, per channel.
inline scene::Color mean_radiance(const scene::Scene& s, const solver::Solution& sol) {
  double a = 0;
  scene::Color m{};
  for (std::size_t t = 0; t < s.triangle_count(); ++t) {
    if (!s.material_of(t).diffuse()) continue;
    a += s.area()[t];
    m.r += s.area()[t] * (sol.emitted[t].r + sol.reflected[t].r);
    m.g += s.area()[t] * (sol.emitted[t].g + sol.reflected[t].g);
    m.b += s.area()[t] * (sol.emitted[t].b + sol.reflected[t].b);
  }
  return {m.r / a, m.g / a, m.b / a};
}

/// L0 sum_{j <= M+1} rho^j: the furnace's radiance with M bounces (truncated walks).
inline double truncated_series(double rho, double l0, std::uint32_t m) {
  double sum = 0, p = 1;
  for (std::uint32_t j = 0; j <= m + 1; ++j, p *= rho) sum += p;
  return l0 * sum;
}

}  // namespace qmcrad::test
