// The exact tally (tally.hpp): sums with carries, differences with borrows modulo 2^128,
// order, and the conversion to the nearest double of the 128-bit integer.
#include "qmcrad/solver/tally.hpp"

#include <cmath>
#include <cstdint>
#include <limits>

#include <gtest/gtest.h>

namespace sv = qmcrad::solver;

namespace {

constexpr std::uint64_t kMax = std::numeric_limits<std::uint64_t>::max();

TEST(Tally, SumsCarryAndDifferencesBorrow) {
  sv::Tally t(kMax);
  t += 1;
  EXPECT_EQ(t, sv::Tally::from_words(0, 1));
  t -= 1;  // back below 2^64
  EXPECT_EQ(t, sv::Tally(kMax));
  sv::Tally zero;
  zero -= 5;  // modulo 2^128: a term taken away before a later one puts it back
  zero += 7;
  EXPECT_EQ(zero, sv::Tally(2));
  sv::Tally a = sv::Tally::from_words(kMax, 3), b = sv::Tally::from_words(2, 4);
  EXPECT_EQ(a + b, sv::Tally::from_words(1, 8));
  EXPECT_LT(sv::Tally::from_words(kMax, 0), sv::Tally::from_words(0, 1));
  EXPECT_GT(sv::Tally::from_words(1, 1), sv::Tally::from_words(0, 1));
}

TEST(Tally, ConvertsToTheNearestDouble) {
  EXPECT_EQ(sv::Tally(12345).to_double(), 12345.0);
  EXPECT_EQ(static_cast<double>(sv::Tally::from_words(0, 1)), std::ldexp(1.0, 64));
  // 2^116 + 2^63 is halfway between two doubles (their spacing there is 2^64): ties go to
  // the even one, 2^116; one more is nearer 2^116 + 2^64. A sum of the words' conversions
  // (2^116 + double(2^63 + 1)) rounds twice and gets the second wrong.
  const std::uint64_t half = std::uint64_t{1} << 63, top = std::uint64_t{1} << 52;
  EXPECT_EQ(sv::Tally::from_words(half, top).to_double(), std::ldexp(1.0, 116));
  EXPECT_EQ(sv::Tally::from_words(half + 1, top).to_double(), std::ldexp(1.0, 116) + std::ldexp(1.0, 64));
}

}  // namespace
