#pragma once
// An exact tally: a sum of unsigned 64-bit counts (the particle pass's power, in 2^-60
// units of S_c / N) as an unsigned 128-bit integer in two words. 2^64 paths of the largest
// power (below 3 x 2^60) fit, and the sum is the same integer in any order of addition,
// which is why the tallies are thread- and rank-independent to the last bit.

#include <compare>
#include <cstdint>

namespace qmcrad::solver {

class Tally {
 public:
  constexpr Tally() = default;
  /// A count (implicit: every 64-bit count is a tally).
  constexpr Tally(std::uint64_t count) : low_(count) {}
  /// The integer high 2^64 + low.
  static constexpr Tally from_words(std::uint64_t low, std::uint64_t high) {
    Tally t(low);
    t.high_ = high;
    return t;
  }
  constexpr std::uint64_t low() const { return low_; }
  constexpr std::uint64_t high() const { return high_; }

  /// Sums and differences modulo 2^128 (a walk's tally of what it absorbed may take a
  /// term away that a later one puts back: the total is exact).
  constexpr Tally& operator+=(std::uint64_t v) {
    low_ += v;
    high_ += low_ < v ? 1u : 0u;
    return *this;
  }
  constexpr Tally& operator-=(std::uint64_t v) {
    high_ -= low_ < v ? 1u : 0u;
    low_ -= v;
    return *this;
  }
  constexpr Tally& operator+=(const Tally& o) {
    low_ += o.low_;
    high_ += o.high_ + (low_ < o.low_ ? 1u : 0u);
    return *this;
  }
  friend constexpr Tally operator+(Tally a, const Tally& b) { return a += b; }

  /// The nearest double (ties to even), as a conversion of the integer would round it.
  double to_double() const;
  explicit operator double() const { return to_double(); }

  friend constexpr bool operator==(const Tally&, const Tally&) = default;
  friend constexpr std::strong_ordering operator<=>(const Tally& a, const Tally& b) {
    if (a.high_ != b.high_) return a.high_ <=> b.high_;
    return a.low_ <=> b.low_;
  }

 private:
  std::uint64_t low_ = 0, high_ = 0;
};

}  // namespace qmcrad::solver
