#pragma once
// The particle pass's choice among a scene's emitters (internal; ParticlePass holds one).

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include "qmcrad/scene/scene.hpp"

#include "emitters/emitters.hpp"

namespace qmcrad::solver::detail {

// The particle pass's choice among a scene's emitters (emitters.hpp): emitter k with
// probability w_k / W, w_k its power normalised per channel (the sum over the channels of
// its power over the channel's total), W their sum; a path from it starts with power
// (Phi_kc / S_c) (W / w_k) in 2^-60 units of S_c / N per channel c.
class PowerTable {
 public:
  // Throws std::invalid_argument when nothing emits.
  explicit PowerTable(const scene::Scene& scene);
  // The same from the scene's emitters, already made (a ParticlePass's).
  explicit PowerTable(const Emitters& emitters);
  // Total emitted power per channel, S_c (both sides of two-sided emitters).
  const scene::Color& total_power() const { return total_; }

  struct Start {
    std::uint32_t emitter;               // its index among the scene's emitters
    EmitterRef ref;                      // how to reach it
    double r;                            // the selection coordinate's remainder, in [0, 1)
    std::array<std::uint64_t, 3> power;  // in 2^-60 units of S_c / N
  };
  Start pick(double u) const;
  // For a caller that starts many paths at once: prefetch_cell(u) fetches the guide's
  // cell pick(u) reads first, then prefetch_emitter(u) (reading that cell) the record
  // it reads next, so that pick(u) finds both in cache. Neither changes pick's answer.
  void prefetch_cell(double u) const { __builtin_prefetch(&guide_[cell(u * emitters_.back().cdf)]); }
  void prefetch_emitter(double u) const {  // (a cell's first may be one past the last: powers that all underflowed)
    __builtin_prefetch(emitters_.data() + guide_[cell(u * emitters_.back().cdf)].first);
  }

 private:
  // The guide's cell of x in [0, total], before rounding is corrected (pick()).
  std::size_t cell(double x) const {
    return static_cast<std::size_t>(
        static_cast<std::int64_t>(std::clamp(x * cells_per_weight_, 0.0, static_cast<double>(emitters_.size() - 1))));
  }

  // What pick() reads of emitter k, together (one cache line in a scene of 10^6 emitters).
  struct Entry {
    double cdf, lo, weight;  // the cdf after and before it, its weight (their difference)
    EmitterRef ref;
    std::array<std::uint64_t, 3> power;
  };
  std::vector<Entry> emitters_;
  // A guide to the cdf (the cutpoint method): cell j of emitters_.size() equal cells of
  // [0, total) begins at bound, and first is the first emitter whose cdf exceeds it, where
  // pick()'s search starts: O(1) expected, the binary search's answer exactly.
  struct Cell {
    double bound;
    std::uint32_t first;
  };
  std::vector<Cell> guide_;
  double cells_per_weight_ = 0;
  scene::Color total_;
};

}  // namespace qmcrad::solver::detail
