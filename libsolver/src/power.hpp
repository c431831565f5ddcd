#pragma once
// A particle's power (internal), integer units of 2^-60 S_c / N per channel (particle.hpp),
// and the exact sums of the tallies.

#include <algorithm>
#include <array>
#include <cstdint>

#include "qmcrad/qmc/bits.hpp"
#include "qmcrad/scene/scene.hpp"
#include "qmcrad/solver/particle.hpp"

namespace qmcrad::solver::detail {

inline void add(std::array<Tally, 3>& into, const std::array<std::uint64_t, 3>& p) {
  for (std::size_t c = 0; c < 3; ++c) into[c] += p[c];
}

inline bool zero(const std::array<std::uint64_t, 3>& p) { return (p[0] | p[1] | p[2]) == 0; }

// P' = round(rho P) per channel (half up: the values are non-negative, and a plain
// conversion is faster than nearbyint, a libm call on baseline x86-64), never above P.
// Powers are below 3 x 2^60 (PowerTable) and rho P below P, so the conversions go through
// int64, one instruction each way (unsigned 64-bit ones branch on the top bit).
inline std::array<std::uint64_t, 3> scaled(const std::array<std::uint64_t, 3>& p, const scene::Color& rho) {
  const double f[3] = {rho.r, rho.g, rho.b};
  std::array<std::uint64_t, 3> out{};
  for (std::size_t c = 0; c < 3; ++c) {
    const double x = f[c] * static_cast<double>(static_cast<std::int64_t>(p[c])) + 0.5;
    out[c] = std::min(p[c], static_cast<std::uint64_t>(static_cast<std::int64_t>(x)));
  }
  return out;
}

// into += before - after, exactly in modular 128-bit arithmetic: a hybrid walk's survivor
// may carry more than it arrived with (its expected power is what arrived), so a term may
// be negative; the total stays the exact integer it sums to.
inline void add_diff(std::array<Tally, 3>& into, const std::array<std::uint64_t, 3>& before,
                     const std::array<std::uint64_t, 3>& after) {
  for (std::size_t c = 0; c < 3; ++c) {
    into[c] += before[c];
    into[c] -= after[c];
  }
}

// s^2, exactly.
inline Tally squared(std::uint64_t s) {
  const qmc::u128 p = static_cast<qmc::u128>(s) * s;
  return Tally::from_words(static_cast<std::uint64_t>(p), static_cast<std::uint64_t>(p >> 64));
}

inline std::uint64_t largest(const std::array<std::uint64_t, 3>& p) { return std::max({p[0], p[1], p[2]}); }

}  // namespace qmcrad::solver::detail
