#include "qmcrad/qmc/generators.hpp"

#include <random>

#include <gtest/gtest.h>

#include "qmcrad/qmc/error.hpp"
#include "qmcrad/qmc/sequence.hpp"

namespace qmc = qmcrad::qmc;

TEST(ParkMiller, KnownStatesAndMinstdRand0) {
  EXPECT_EQ(qmc::lcg_state(1), 16807u);
  EXPECT_EQ(qmc::lcg_state(2), 282475249u);
  EXPECT_EQ(qmc::lcg_state(3), 1622650073u);
  EXPECT_EQ(qmc::lcg_state(10000), 1043618065u);
  std::minstd_rand0 reference(1);
  std::uint64_t x = 1;
  for (int n = 1; n <= 20000; ++n) {
    x = qmc::lcg_next(x);
    ASSERT_EQ(x, reference()) << n;
    if (n % 997 == 0) {
      ASSERT_EQ(qmc::lcg_state(static_cast<std::uint64_t>(n)), x);
    }
  }
  EXPECT_EQ(qmc::lcg_state(qmc::kLcgPeriod), 1u);  // 16807 is a primitive root mod 2^31-1
}

TEST(ParkMiller, SequenceLaysTheStreamOutByPoint) {
  // Point i, coordinate j is stream element i*dims + j, i.e. state x_(i*dims + j + 1).
  const qmc::Sequence seq({.kind = qmc::SequenceKind::Lcg, .dims = 1});
  EXPECT_EQ(seq.sample(9999, 0) * static_cast<double>(qmc::kMersenne31), 1043618065.0);
  const qmc::Sequence seq5({.kind = qmc::SequenceKind::Lcg, .dims = 5});
  std::vector<double> p(5);
  seq5.point(1999, p);
  EXPECT_EQ(p[4] * static_cast<double>(qmc::kMersenne31), 1043618065.0);
  for (std::uint32_t j = 0; j < 5; ++j) EXPECT_EQ(p[j], seq5.sample(1999, j));
  // The seed shifts the stream.
  const qmc::Sequence shifted({.kind = qmc::SequenceKind::Lcg, .dims = 1, .seed = 3});
  EXPECT_EQ(shifted.sample(9996, 0), seq.sample(9999, 0));
}

TEST(ParkMiller, RefusesPositionsPastThePeriod) {
  const qmc::Sequence seq({.kind = qmc::SequenceKind::Lcg, .dims = 62});
  const std::uint64_t last = (qmc::kLcgPeriod - 1) / 62;  // point whose last element fits
  std::vector<double> p(62);
  EXPECT_NO_THROW(seq.point(last - 1, p));
  EXPECT_THROW(seq.point(last + 1, p), qmc::QmcError);
  EXPECT_THROW(seq.sample(1ULL << 40, 0), qmc::QmcError);
  try {
    seq.sample(1ULL << 62, 3);
    FAIL();
  } catch (const qmc::QmcError& e) {
    EXPECT_NE(std::string(e.what()).find("period"), std::string::npos) << e.what();
  }
}

TEST(InversiveCongruential, RandomAccessMatchesTheRecurrence) {
  std::uint64_t x = 0;  // x_0 = 0, x_1 = inv(0) + 1 = 1, x_2 = 2, x_3 = 3/2 ...
  EXPECT_EQ(qmc::icg_state(0), 0u);
  for (std::uint64_t n = 1; n <= 20000; ++n) {
    x = qmc::icg_next(x);
    if (n < 50 || n % 331 == 0) {
      ASSERT_EQ(qmc::icg_state(n), x) << n;
    }
  }
  EXPECT_EQ(qmc::icg_state(3), (3 * qmc::inverse_mod(2, qmc::kMersenne31)) % qmc::kMersenne31);
}

TEST(InversiveCongruential, HasMaximalPeriod) {
  // The Moebius matrix [[1,1],[1,0]] must have order p + 1 = 2^31 in PGL(2, p): then its
  // orbit is the whole projective line and the ICG (the orbit minus infinity) has period p.
  // M^(2^31) must be a scalar matrix and M^(2^30) must not.
  const qmc::Mat2 full = qmc::mat2_pow_mod({1, 1, 1, 0}, 1ULL << 31, qmc::kMersenne31);
  EXPECT_EQ(full[1], 0u);
  EXPECT_EQ(full[2], 0u);
  EXPECT_EQ(full[0], full[3]);
  const qmc::Mat2 half = qmc::mat2_pow_mod({1, 1, 1, 0}, 1ULL << 30, qmc::kMersenne31);
  EXPECT_FALSE(half[1] == 0 && half[2] == 0 && half[0] == half[3]);
  EXPECT_EQ(qmc::icg_state(qmc::kIcgPeriod), 0u);
  EXPECT_EQ(qmc::icg_state(qmc::kIcgPeriod + 5), qmc::icg_state(5));
}

TEST(InversiveCongruential, SequenceValues) {
  const qmc::Sequence seq({.kind = qmc::SequenceKind::Icg, .dims = 3});
  std::vector<double> p(3);
  seq.point(10, p);  // elements 30, 31, 32 -> states 31, 32, 33
  for (std::uint32_t j = 0; j < 3; ++j) {
    EXPECT_EQ(p[j], static_cast<double>(qmc::icg_state(31 + j)) / static_cast<double>(qmc::kMersenne31));
    EXPECT_EQ(p[j], seq.sample(10, j));
  }
}

TEST(Philox, KnownAnswerVectors) {
  // Random123's kat_vectors for philox4x32-10: counter, key -> output.
  using W4 = std::array<std::uint32_t, 4>;
  EXPECT_EQ(qmc::philox4x32_10({0, 0, 0, 0}, {0, 0}), (W4{0x6627e8d5, 0xe169c58d, 0xbc57ac4c, 0x9b00dbd8}));
  EXPECT_EQ(qmc::philox4x32_10({0xffffffff, 0xffffffff, 0xffffffff, 0xffffffff}, {0xffffffff, 0xffffffff}),
            (W4{0x408f276d, 0x41c83b0e, 0xa20bc7c6, 0x6d5451fd}));
  EXPECT_EQ(qmc::philox4x32_10({0x243f6a88, 0x85a308d3, 0x13198a2e, 0x03707344}, {0xa4093822, 0x299f31d0}),
            (W4{0xd16cfe09, 0x94fdcceb, 0x5001e420, 0x24126ea1}));
}

TEST(ModularArithmetic, InverseAndPower) {
  for (std::uint64_t x : {1ULL, 2ULL, 3ULL, 16807ULL, 2147483646ULL, 123456789ULL}) {
    EXPECT_EQ(x * qmc::inverse_mod(x, qmc::kMersenne31) % qmc::kMersenne31, 1u) << x;
    EXPECT_EQ(qmc::inverse_mod(x, qmc::kMersenne31), qmc::pow_mod(x, qmc::kMersenne31 - 2, qmc::kMersenne31));
  }
  EXPECT_EQ(qmc::inverse_mod(0, qmc::kMersenne31), 0u);
}

TEST(InversiveCongruential, BatchedPointsMatchSingleSamplesAcrossChunksAndZeros) {
  // point() steps projectively in chunks of 64 with one batch inversion each; 150
  // dimensions cross two chunk boundaries. Seed 2147483645 puts the stream's x = 0
  // (element p - 1) inside point 0 at dimension 1, where the map skips infinity.
  const qmc::Sequence seq({.kind = qmc::SequenceKind::Icg, .dims = 150, .seed = qmc::kIcgPeriod - 2});
  std::vector<double> p(150);
  for (std::uint64_t i : {0ULL, 1ULL, 977ULL}) {
    seq.point(i, p);
    for (std::uint32_t j = 0; j < 150; ++j) ASSERT_EQ(p[j], seq.sample(i, j)) << i << " " << j;
  }
  seq.point(0, p);
  EXPECT_EQ(p[1], 0.0);
  EXPECT_EQ(p[2], 1.0 / static_cast<double>(qmc::kMersenne31));
}
