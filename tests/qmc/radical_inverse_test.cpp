#include "qmcrad/qmc/radical_inverse.hpp"

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "qmcrad/qmc/error.hpp"

namespace qmc = qmcrad::qmc;

namespace {

// The exact Phi_b(i) as a long double: the digits folded into a 128-bit numerator over
// b^D (< 2^64 b, so it fits), divided in 80-bit extended precision (relative error 2^-63,
// 1/1000 of a double ulp): a reference far finer than what is being checked.
long double exact_radical_inverse(std::uint32_t b, std::uint64_t i) {
  qmc::u128 numerator = 0, denominator = 1;
  while (i != 0) {
    numerator = numerator * b + i % b;
    denominator *= b;
    i /= b;
  }
  return static_cast<long double>(numerator) / static_cast<long double>(denominator);
}

double ulps_apart(double computed, long double exact) {
  const double e = static_cast<double>(exact);
  const double ulp = std::nextafter(e, 2.0) - e;
  return static_cast<double>(std::fabs(static_cast<long double>(computed) - exact) / static_cast<long double>(ulp));
}

}  // namespace

TEST(FastDiv, MatchesHardwareDivision) {
  std::mt19937_64 rng(42);
  const std::uint64_t max = std::numeric_limits<std::uint64_t>::max();
  std::vector<std::uint64_t> divisors{1,
                                      2,
                                      3,
                                      5,
                                      7,
                                      10,
                                      11,
                                      13,
                                      67,
                                      293,
                                      65521,
                                      1299709,
                                      2147483647ULL,
                                      (1ULL << 32) + 15,
                                      (1ULL << 63) - 25,
                                      1ULL << 63,
                                      (1ULL << 63) + 1,
                                      max};
  for (int k = 0; k < 50; ++k) divisors.push_back(rng() >> (rng() % 64));
  for (std::uint64_t d : divisors) {
    if (d == 0) continue;
    const qmc::FastDiv div(d);
    std::vector<std::uint64_t> numerators{0, 1, d - 1, d, d + 1, max, max - 1, max / d * d, max / d * d - 1};
    for (int k = 0; k < 2000; ++k) numerators.push_back(rng() >> (rng() % 64));
    for (std::uint64_t n : numerators) ASSERT_EQ(div.quotient(n), n / d) << n << " / " << d;
  }
}

TEST(RadicalInverse, KnownValues) {
  EXPECT_EQ(qmc::radical_inverse(2, 0), 0.0);
  EXPECT_EQ(qmc::radical_inverse(2, 1), 0.5);
  EXPECT_EQ(qmc::radical_inverse(2, 6), 0.375);
  EXPECT_EQ(qmc::radical_inverse(3, 1), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(qmc::radical_inverse(3, 5), 7.0 / 9.0);  // 5 = 12_3 -> 0.21_3
  EXPECT_DOUBLE_EQ(qmc::radical_inverse(5, 7), 2.0 / 5.0 + 1.0 / 25.0);
  EXPECT_THROW(qmc::radical_inverse(1, 3), qmc::QmcError);
}

TEST(RadicalInverse, WithinHalfAnUlpOfExactForAll64BitIndices) {
  // Claimed in radical_inverse.hpp: one rounding to nearest after an 80-bit quotient,
  // so 0.5 ulp plus 2^-11 ulp; the 80-bit reference adds its own 2^-11 ulp: 0.5 + 2^-10.
  // Base 2 rounds toward zero instead (to keep dyadic intervals): below 1 ulp, never above.
  std::mt19937_64 rng(7);
  const auto primes = qmc::first_primes(200);
  std::vector<std::uint32_t> bases(primes.begin(), primes.end());
  bases.push_back(65521);
  bases.push_back(1299709);
  double worst = 0;
  for (std::uint32_t b : bases) {
    const qmc::Radix radix(b);
    std::vector<std::uint64_t> indices{
        1, 2, b - 1ULL, b, std::numeric_limits<std::uint64_t>::max(), 1ULL << 63, (1ULL << 63) - 1};
    std::uint64_t p = 1;
    for (unsigned d = 0; d < radix.max_digits; ++d) p *= b;
    indices.push_back(p - 1);  // all digits b-1
    indices.push_back(p);      // only the digit past the first K
    if (p <= std::numeric_limits<std::uint64_t>::max() / 2) indices.push_back(2 * p);
    for (int k = 0; k < 3000; ++k) indices.push_back(rng() >> (rng() % 64));
    for (std::uint64_t i : indices) {
      const double v = qmc::radical_inverse(radix, i);
      ASSERT_GE(v, 0.0);
      ASSERT_LT(v, 1.0) << "base " << b << " index " << i;
      if (i == 0) continue;
      const long double exact = exact_radical_inverse(b, i);
      if (exact >= static_cast<long double>(qmc::kOneMinusEpsilon)) continue;  // clamped below 1
      const double e = ulps_apart(v, exact);
      worst = std::max(worst, e);
      if (b == 2) {
        ASSERT_LT(e, 1.0) << "index " << i;
        ASSERT_LE(static_cast<long double>(v), exact) << "index " << i;
      } else {
        ASSERT_LE(e, 0.5 + 0x1p-10) << "base " << b << " index " << i;
      }
    }
  }
  RecordProperty("worst_ulp", std::to_string(worst));
}

TEST(RadicalInverse, UsesTheDigitPastTheFirstK) {
  // 5^27 < 2^64 is the largest power of 5 that fits; i = 5^27 has only digit 27 set.
  std::uint64_t p = 1;
  for (int d = 0; d < 27; ++d) p *= 5;
  EXPECT_GT(qmc::radical_inverse(5, p), 0.0);
  EXPECT_NEAR(qmc::radical_inverse(5, p) / std::pow(5.0, -28.0), 1.0, 1e-15);
  EXPECT_NEAR(qmc::radical_inverse(5, 2 * p) / std::pow(5.0, -28.0), 2.0, 1e-15);
}

TEST(RadicalInverse, Base2IsExactBitReversal) {
  EXPECT_EQ(qmc::radical_inverse(2, 1ULL << 63), 0x1p-64);
  EXPECT_EQ(qmc::radical_inverse(2, std::numeric_limits<std::uint64_t>::max()), qmc::kOneMinusEpsilon);
  EXPECT_EQ(qmc::radical_inverse(2, 3ULL << 62), 0x1p-64 + 0x1p-63);
}

TEST(RadicalInverse, DigitsFoldToTheSameValue) {
  const qmc::Radix radix(7);
  std::mt19937_64 rng(3);
  std::vector<std::uint32_t> digits(radix.max_digits + 1);
  for (int k = 0; k < 1000; ++k) {
    const std::uint64_t i = rng();
    const unsigned n = qmc::index_digits(radix, i, digits);
    EXPECT_EQ(qmc::fold_digits(radix, std::span(digits.data(), n)), qmc::radical_inverse(radix, i));
  }
}

TEST(Primes, FirstPrimesAndLimits) {
  const auto p = qmc::first_primes(10);
  EXPECT_EQ(p, (std::vector<std::uint32_t>{2, 3, 5, 7, 11, 13, 17, 19, 23, 29}));
  EXPECT_EQ(qmc::first_primes(qmc::kMaxPrimes).back(), 1299709u);
  EXPECT_THROW(qmc::first_primes(qmc::kMaxPrimes + 1), qmc::QmcError);
  EXPECT_EQ(qmc::next_prime(62), 67u);
  EXPECT_EQ(qmc::next_prime(3), 3u);
  EXPECT_EQ(qmc::next_prime(1), 2u);
}
