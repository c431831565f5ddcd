#pragma once
// The radical inverse Phi_b (docs/ALGORITHM.md eq. 14) and what the base-b sequences share:
// the digits of a 64-bit index, primes, and the folding of digits into a value in [0, 1).
//
// Exactness: every digit of a 64-bit index is used (no overflow, no truncation of the
// index). Base 2 is an exact bit reversal, rounded toward zero to 53 significant bits.
// Other bases sum the first d <= K digits (K: the most with b^K < 2^64) as an exact
// integer N, add the one digit a 64-bit index can have past them, and divide once in
// x87 extended precision, where N and b^d are exact: (N + a_K / b) / b^d. The result is
// the exact rational rounded to nearest but for the rare double rounding, within
// 0.5 + 2^-10 ulp (tests/qmc/radical_inverse_test.cpp measures it).

#include <cstdint>
#include <span>
#include <vector>

#include "qmcrad/qmc/bits.hpp"

namespace qmcrad::qmc {

/// The arithmetic of one base b >= 2, precomputed once.
struct Radix {
  explicit Radix(std::uint32_t base);

  std::uint32_t base;
  FastDiv div;
  /// K: the most digits whose integer b^K fits in 64 bits; a 64-bit index has at most K+1.
  unsigned max_digits;
  /// Digits a scramble must set so that the value resolves 2^-53: the smallest P with
  /// b^P >= 2^53, at most K + 1.
  unsigned precision_digits;
  /// b^d, d = 0..K, exact in the 64-bit significand of long double.
  std::vector<long double> power;
};

/// Phi_b(i) in [0, 1) for any base b >= 2.
double radical_inverse(const Radix& radix, std::uint64_t i);
/// Convenience overload that builds the Radix (slower: use the Radix form in loops).
double radical_inverse(std::uint32_t base, std::uint64_t i);

/// Writes the base-b digits of i, least significant first, into digits (which must hold
/// radix.max_digits + 1 entries); returns how many there are (0 for i = 0).
unsigned index_digits(const Radix& radix, std::uint64_t i, std::span<std::uint32_t> digits);

/// Folds output digits y_0, y_1, ... (y_0 the most significant: value = sum y_r b^-(r+1))
/// into a double in [0, 1). count may be up to max_digits + 1.
double fold_digits(const Radix& radix, std::span<const std::uint32_t> digits);

/// The first count primes (2, 3, 5, ...). Throws QmcError past kMaxPrimes.
std::vector<std::uint32_t> first_primes(std::size_t count);
/// The smallest prime >= n (n <= 2^31).
std::uint32_t next_prime(std::uint32_t n);
bool is_prime(std::uint64_t n);

/// How many primes first_primes serves: Halton and Hammersley support this many
/// dimensions (the 100000th prime is 1299709).
inline constexpr std::size_t kMaxPrimes = 100000;

}  // namespace qmcrad::qmc
