#pragma once
// Small integer helpers shared by the sequences: 64-bit fixed point to floating point,
// bit reversal, hashing, and fast division by an invariant divisor.

#include <bit>
#include <cmath>
#include <cstdint>

namespace qmcrad::qmc {

/// 128-bit unsigned arithmetic (a GCC/Clang extension; __extension__ keeps -Wpedantic quiet).
__extension__ typedef unsigned __int128 u128;

/// The largest double and float below 1: every sample is at most these.
inline constexpr double kOneMinusEpsilon = 0x1.fffffffffffffp-1;
inline constexpr float kOneMinusEpsilonF = 0x1.fffffep-1f;

/// A 64-bit binary fraction x / 2^64 as a double, rounded toward zero to 53 significant
/// bits: exact for small values (2^-64 stays 2^-64), within 1 ulp below the exact value
/// otherwise, and never 1.0. Rounding toward zero (not to nearest) keeps every point
/// inside the dyadic interval it lies in exactly, since the interval ends are doubles, so
/// net properties survive the conversion.
/// The conversion is signed: an unsigned 64-bit one costs baseline x86-64 a branch on the
/// top bit, mispredicted for half of all points.
inline double fixed_to_double(std::uint64_t x) {
  const int drop = 11 - std::countl_zero(x);                                          // bits past the 53 significant ones
  if (drop <= 0) return static_cast<double>(static_cast<std::int64_t>(x)) * 0x1p-64;  // below 2^53: exact
  x &= ~((std::uint64_t{1} << drop) - 1);  // 53 significant bits, the lowest (at least) clear
  return static_cast<double>(static_cast<std::int64_t>(x >> 1)) * 0x1p-63;
}

/// The same binary fraction as a float, rounded toward zero to 24 significant bits.
inline float fixed_to_float(std::uint64_t x) {
  const int drop = 40 - std::countl_zero(x);
  if (drop <= 0) return static_cast<float>(static_cast<std::int64_t>(x)) * 0x1p-64f;  // below 2^24: exact
  x &= ~((std::uint64_t{1} << drop) - 1);
  return static_cast<float>(static_cast<std::int64_t>(x >> 1)) * 0x1p-63f;
}

/// A double in [0, 1) as a float, rounded down so that it stays below 1 and on the same
/// side of every float-representable interval boundary.
inline float double_to_float(double x) {
  float f = static_cast<float>(x);
  if (static_cast<double>(f) > x) f = std::nextafter(f, 0.0f);
  return f;
}

inline std::uint64_t reverse_bits(std::uint64_t v) {
  v = ((v >> 1) & 0x5555555555555555ULL) | ((v & 0x5555555555555555ULL) << 1);
  v = ((v >> 2) & 0x3333333333333333ULL) | ((v & 0x3333333333333333ULL) << 2);
  v = ((v >> 4) & 0x0F0F0F0F0F0F0F0FULL) | ((v & 0x0F0F0F0F0F0F0F0FULL) << 4);
  return __builtin_bswap64(v);
}

/// A strong 64-bit mixer (the SplitMix64 / Stafford "mix13" finaliser): a bijection whose
/// output bits each depend on all input bits.
inline constexpr std::uint64_t mix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

/// Hash of a seed with up to two more words, for seeding randomisations per
/// (seed, dimension, purpose). Distinct inputs give independent-looking outputs.
inline constexpr std::uint64_t hash_words(std::uint64_t a, std::uint64_t b, std::uint64_t c = 0) {
  std::uint64_t h = mix64(a + 0x9e3779b97f4a7c15ULL);
  h = mix64(h ^ (b + 0x632be59bd9b4e019ULL));
  return mix64(h ^ (c + 0x85157af5ULL));
}

/// Division of 64-bit integers by an invariant divisor d >= 1 with one multiply-high,
/// an add and two shifts (Granlund & Montgomery 1994, fig. 4.1): exact for every n.
class FastDiv {
 public:
  FastDiv() = default;
  explicit FastDiv(std::uint64_t d) : d_(d) {
    unsigned l = 0;  // l = ceil(log2 d)
    while (l < 64 && (std::uint64_t{1} << l) < d) ++l;
    const u128 two_l = static_cast<u128>(1) << l;
    m_ = static_cast<std::uint64_t>(((two_l - d) << 64) / d + 1);
    shift_ = l == 0 ? 0 : l - 1;
    sh1_ = l == 0 ? 0 : 1;
  }
  std::uint64_t divisor() const { return d_; }
  std::uint64_t quotient(std::uint64_t n) const {
    const auto t = static_cast<std::uint64_t>((static_cast<u128>(m_) * n) >> 64);
    return (t + ((n - t) >> sh1_)) >> shift_;
  }

 private:
  std::uint64_t d_ = 1, m_ = 1;
  unsigned shift_ = 0, sh1_ = 0;
};

}  // namespace qmcrad::qmc
