#pragma once
// Pseudo-random baselines, each with random access by stream position:
// - Park–Miller minimal standard LCG: x <- 16807 x mod (2^31 - 1), x_0 = 1 (= std::minstd_rand0);
//   x_n = 16807^n mod (2^31 - 1), so any position costs one modular power.
// - Inversive congruential generator: x <- a * inv(x) + b mod p, inv(0) = 0, p = 2^31 - 1,
//   a = b = 1, x_0 = 0. It is the orbit of the Moebius map x -> b + a/x on the projective
//   line with the point at infinity left out, so x_n is a 2x2 matrix power (see generators.cpp).
// - Philox4x32-10 (Salmon et al. 2011), a counter-based generator: 4 words from a 128-bit
//   counter and a 64-bit key, the "independent" modern baseline.

#include <array>
#include <cstdint>

namespace qmcrad::qmc {

inline constexpr std::uint64_t kMersenne31 = 2147483647;  // 2^31 - 1, prime

/// (a^e) mod m for m < 2^32.
std::uint64_t pow_mod(std::uint64_t a, std::uint64_t e, std::uint64_t m);
/// The inverse of x mod the prime p (0 for x = 0, as the ICG defines it).
std::uint64_t inverse_mod(std::uint64_t x, std::uint64_t p);

/// Park–Miller: the n-th state x_n (x_0 = 1). Period 2^31 - 2.
std::uint64_t lcg_state(std::uint64_t n);
inline constexpr std::uint64_t kLcgMultiplier = 16807;
inline constexpr std::uint64_t kLcgPeriod = kMersenne31 - 1;
inline std::uint64_t lcg_next(std::uint64_t x) { return (kLcgMultiplier * x) % kMersenne31; }

/// ICG (p = 2^31 - 1, a = b = 1): the n-th state x_n (x_0 = 0). Period p (maximal; the
/// tests check the matrix order that proves it).
std::uint64_t icg_state(std::uint64_t n);
inline constexpr std::uint64_t kIcgPeriod = kMersenne31;
inline std::uint64_t icg_next(std::uint64_t x) { return (inverse_mod(x, kMersenne31) + 1) % kMersenne31; }

/// A 2x2 matrix mod p (row-major), for the ICG's Moebius form. Exposed for tests.
using Mat2 = std::array<std::uint64_t, 4>;
Mat2 mat2_pow_mod(Mat2 m, std::uint64_t e, std::uint64_t p);

/// Philox4x32 with 10 rounds.
std::array<std::uint32_t, 4> philox4x32_10(std::array<std::uint32_t, 4> counter, std::array<std::uint32_t, 2> key);

}  // namespace qmcrad::qmc
