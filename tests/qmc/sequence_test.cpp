#include "qmcrad/qmc/sequence.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <numeric>
#include <random>
#include <thread>

#include <boost/random/faure.hpp>
#include <boost/random/sobol.hpp>
#include <gtest/gtest.h>

#include "qmcrad/qmc/error.hpp"
#include "qmcrad/qmc/scramble.hpp"

namespace qmc = qmcrad::qmc;
using qmc::SequenceKind;

namespace {

qmc::Sequence make(SequenceKind kind, std::uint32_t dims, std::uint64_t seed = 0) {
  return qmc::Sequence({.kind = kind, .dims = dims, .seed = seed, .points = 1ULL << 40});
}

std::vector<SequenceKind> all_kinds() {
  std::vector<SequenceKind> kinds;
  for (const auto& s : qmc::sequence_catalogue()) kinds.push_back(s.kind);
  return kinds;
}

std::string name(SequenceKind k) { return std::string(qmc::sequence_info(k).name); }

}  // namespace

TEST(Sequence, HaltonKnownValues) {
  const auto seq = make(SequenceKind::Halton, 2);
  const double expected[8][2] = {{0, 0},           {1. / 2, 1. / 3}, {1. / 4, 2. / 3}, {3. / 4, 1. / 9},
                                 {1. / 8, 4. / 9}, {5. / 8, 7. / 9}, {3. / 8, 2. / 9}, {7. / 8, 5. / 9}};
  for (std::uint64_t i = 0; i < 8; ++i)
    for (std::uint32_t j = 0; j < 2; ++j) EXPECT_DOUBLE_EQ(seq.sample(i, j), expected[i][j]) << i << "," << j;
}

TEST(Sequence, SobolKnownValuesNaturalOrder) {
  const auto seq = make(SequenceKind::Sobol, 3);
  const double expected[8][3] = {{0, 0, 0},          {.5, .5, .5},       {.25, .75, .75},    {.75, .25, .25},
                                 {.125, .625, .375}, {.625, .125, .875}, {.375, .375, .625}, {.875, .875, .125}};
  for (std::uint64_t i = 0; i < 8; ++i)
    for (std::uint32_t j = 0; j < 3; ++j) EXPECT_EQ(seq.sample(i, j), expected[i][j]) << i << "," << j;
}

TEST(Sequence, FaureKnownValuesBase3) {
  const auto seq = make(SequenceKind::Faure, 3);
  EXPECT_EQ(seq.base(0), 3u);
  const int expected[9][3] = {{0, 0, 0}, {3, 3, 3}, {6, 6, 6}, {1, 4, 7}, {4, 7, 1},
                              {7, 1, 4}, {2, 8, 5}, {5, 2, 8}, {8, 5, 2}};  // ninths
  for (std::uint64_t i = 0; i < 9; ++i)
    for (std::uint32_t j = 0; j < 3; ++j) EXPECT_DOUBLE_EQ(seq.sample(i, j), expected[i][j] / 9.0) << i << "," << j;
  EXPECT_EQ(make(SequenceKind::Faure, 62).base(0), 67u);  // the paper's 2M+4 = 62 dimensions
  EXPECT_EQ(make(SequenceKind::Faure, 1).base(0), 2u);
}

TEST(Sequence, HammersleyFirstCoordinateIsIOverN) {
  const qmc::Sequence seq({.kind = SequenceKind::Hammersley, .dims = 3, .points = 10});
  for (std::uint64_t i = 0; i < 10; ++i) {
    EXPECT_DOUBLE_EQ(seq.sample(i, 0), static_cast<double>(i) / 10.0);
    EXPECT_EQ(seq.sample(i, 1), qmc::radical_inverse(2, i));
    EXPECT_EQ(seq.sample(i, 2), qmc::radical_inverse(3, i));
  }
  EXPECT_THROW(seq.sample(10, 0), qmc::QmcError);
  EXPECT_THROW(qmc::Sequence({.kind = SequenceKind::Hammersley, .dims = 2}), qmc::QmcError);
}

TEST(Sequence, AgreesWithBoostSobol) {
  // Boost.Random runs Sobol in Gray-code order from index 1: its n-th point (from 0) is
  // the natural-order point gray(n + 1). Same Joe-Kuo table, 64-bit columns: the values
  // agree bit for bit after our truncation to 53 bits.
  for (std::uint32_t dims : {5u, 40u, 300u}) {
    boost::random::sobol gen(dims);
    const auto seq = make(SequenceKind::Sobol, dims);
    for (std::uint64_t n = 0; n < 3000; ++n) {
      const std::uint64_t i = (n + 1) ^ ((n + 1) >> 1);
      for (std::uint32_t j = 0; j < dims; ++j) {
        const std::uint64_t b = gen();
        ASSERT_EQ(seq.sample(i, j), qmc::fixed_to_double(b)) << "dims " << dims << " point " << i << " dim " << j;
      }
    }
  }
}

TEST(Sequence, AgreesWithBoostFaure) {
  // Boost computes Faure points in floating point; ours folds exact digits. Agreement to
  // 1e-14 (a few hundred ulp at most of either) confirms the same construction and order.
  for (std::uint32_t dims : {2u, 3u, 7u, 20u}) {
    boost::random::faure gen(dims);
    const auto seq = make(SequenceKind::Faure, dims);
    for (std::uint64_t i = 0; i < 5000; ++i)
      for (std::uint32_t j = 0; j < dims; ++j) ASSERT_NEAR(seq.sample(i, j), gen(), 1e-14) << dims << " " << i << " " << j;
  }
}

TEST(Sequence, SampleAndPointAgreeInAnyOrderAndFromAnyThread) {
  for (SequenceKind kind : all_kinds()) {
    const auto seq = make(kind, 13, 99);
    const std::uint64_t n = 512;
    std::vector<double> forward(n * 13);
    for (std::uint64_t i = 0; i < n; ++i) seq.point(i, std::span(forward.data() + i * 13, 13));
    std::vector<std::uint64_t> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), std::mt19937_64(5));
    for (std::uint64_t i : order)
      for (std::uint32_t j = 12; j-- > 0;) ASSERT_EQ(seq.sample(i, j), forward[i * 13 + j]) << name(kind);
    // Two threads over interleaved halves reproduce the same values.
    std::vector<double> threaded(n * 13);
    auto work = [&](std::uint64_t first) {
      for (std::uint64_t i = first; i < n; i += 2) seq.point(i, std::span(threaded.data() + i * 13, 13));
    };
    std::thread a(work, 0), b(work, 1);
    a.join();
    b.join();
    ASSERT_EQ(threaded, forward) << name(kind);
  }
}

TEST(Sequence, CoordinateRangesEqualSamples) {
  for (SequenceKind kind : all_kinds()) {
    const qmc::Sequence seq({.kind = kind, .dims = 300, .seed = 5, .points = 1000, .padding = qmc::Padding::ScrambledSobol});
    std::vector<double> out(150);
    for (std::uint64_t i : {0u, 1u, 99u}) {
      for (std::uint32_t first : {0u, 1u, 7u, 150u}) {
        seq.coordinates(i, first, out);
        for (std::uint32_t k = 0; k < 150; ++k) ASSERT_EQ(out[k], seq.sample(i, first + k)) << name(kind) << " " << first + k;
      }
    }
    EXPECT_THROW(seq.coordinates(0, 151, out), qmc::QmcError);
  }
}

TEST(Sequence, CursorEqualsCoordinatesInAnyOrder) {
  // Stepping through consecutive indices (the Sobol kinds' one XOR per dimension), across
  // carries of many bits (2^k - 1 -> 2^k), jumping back and ahead, and past the native
  // dimensions (padding): every coordinate equals the sequence's own.
  for (SequenceKind kind : all_kinds()) {
    const qmc::Sequence seq({.kind = kind, .dims = 40, .seed = 9, .points = 1 << 20, .padding = qmc::Padding::ScrambledSobol});
    const qmc::Sequence narrow(
        {.kind = kind, .dims = 3700, .seed = 9, .points = 1 << 20, .padding = qmc::Padding::ScrambledSobol});
    // A cursor that steps only the first 7 dimensions (the rest from the point): the same.
    for (const auto& [s, stepped] : {std::pair{&seq, ~0u}, std::pair{&narrow, ~0u}, std::pair{&seq, 7u}}) {
      qmc::SequenceCursor cursor(*s, stepped);
      EXPECT_THROW(cursor.coordinates(0, std::span<double>()), qmc::QmcError);  // not placed yet
      std::vector<std::uint64_t> order;
      for (std::uint64_t i = 0; i < 600; ++i) order.push_back(i);
      for (std::uint64_t i = 65530; i < 65540; ++i) order.push_back(i);
      for (std::uint64_t i : {5u, 5u, 4u, 131071u, 7u, 8u}) order.push_back(i);
      std::vector<double> got(12), want(12);
      for (const std::uint64_t i : order) {
        cursor.seek(i);
        ASSERT_EQ(cursor.index(), i);
        for (std::uint32_t first : {0u, 5u, 28u, s->dims() - 12}) {
          cursor.coordinates(first, got);
          s->coordinates(i, first, want);
          ASSERT_EQ(got, want) << name(kind) << " point " << i << " from " << first << " stepping " << stepped;
        }
      }
      std::vector<double> past(2);
      EXPECT_THROW(cursor.coordinates(s->dims() - 1, past), qmc::QmcError);
    }
  }
}

TEST(Sequence, OwenKeysScrambleAsTheirKeys) {
  std::mt19937_64 rng(11);
  for (int k = 0; k < 100000; ++k) {
    const std::uint64_t v = rng(), key = rng();
    ASSERT_EQ(qmc::owen_scramble_base2(v, qmc::OwenKey(key)), qmc::owen_scramble_base2(v, key)) << v << " " << key;
  }
}

TEST(Sequence, CoordinateDoesNotDependOnTotalDimension) {
  // Everything but the kinds whose construction depends on the dimension count: Faure
  // (base = next prime >= dims) and the lcg/icg streams (point i starts at i*dims).
  for (SequenceKind kind : all_kinds()) {
    if (kind == SequenceKind::Faure || kind == SequenceKind::FaurePerm || kind == SequenceKind::FaureOwen ||
        kind == SequenceKind::Lcg || kind == SequenceKind::Icg)
      continue;
    const auto small = make(kind, 4, 17), large = make(kind, 64, 17);
    for (std::uint64_t i = 0; i < 300; ++i)
      for (std::uint32_t j = 0; j < 4; ++j) ASSERT_EQ(small.sample(i, j), large.sample(i, j)) << name(kind);
  }
}

TEST(Sequence, ValuesStayBelowOneNearTheTopOfTheIndexRange) {
  std::mt19937_64 rng(1);
  for (SequenceKind kind : all_kinds()) {
    if (kind == SequenceKind::Lcg || kind == SequenceKind::Icg) continue;  // refuse: past their period
    const qmc::Sequence seq({.kind = kind, .dims = 70, .seed = 3, .points = std::numeric_limits<std::uint64_t>::max()});
    std::vector<std::uint64_t> indices;
    for (std::uint64_t d = 0; d < 64; ++d) indices.push_back((1ULL << 63) - 1 - d);
    indices.push_back(1ULL << 63);
    indices.push_back(std::numeric_limits<std::uint64_t>::max() - 1);
    for (int k = 0; k < 64; ++k) indices.push_back(rng());
    for (std::uint64_t i : indices)
      for (std::uint32_t j = 0; j < 70; ++j) {
        const double v = seq.sample(i, j);
        ASSERT_GE(v, 0.0) << name(kind);
        ASSERT_LT(v, 1.0) << name(kind) << " i=" << i << " j=" << j;
        ASSERT_LT(seq.sample_float(i, j), 1.0f) << name(kind);
      }
  }
}

TEST(Sequence, AllOnesDigitsDoNotRoundToOne) {
  // Base 3, i = 3^40 - 1: Phi = 1 - 3^-40, which is 1.0 in double: it must be clamped.
  std::uint64_t p = 1;
  for (int d = 0; d < 40; ++d) p *= 3;
  const auto seq = make(SequenceKind::Halton, 2);
  EXPECT_EQ(seq.sample(p - 1, 1), qmc::kOneMinusEpsilon);
  EXPECT_EQ(seq.sample_float(p - 1, 1), qmc::kOneMinusEpsilonF);
  EXPECT_EQ(qmc::double_to_float(qmc::kOneMinusEpsilon), qmc::kOneMinusEpsilonF);
  EXPECT_EQ(qmc::fixed_to_float(~0ULL), qmc::kOneMinusEpsilonF);
}

TEST(Sequence, FixedPointConversionsRoundTowardZero) {
  // Against the exact value in long double (64 significant bits: x / 2^64 exactly),
  // truncated to 53 (24) significant bits by hand: every width of x, both ends of each.
  std::mt19937_64 rng(5);
  std::vector<std::uint64_t> xs{0, 1, 2, 3, (1ULL << 53) - 1, 1ULL << 53, (1ULL << 53) + 1, 1ULL << 63, ~0ULL, ~0ULL - 1};
  for (int bits = 1; bits <= 64; ++bits)
    for (int k = 0; k < 200; ++k) xs.push_back((rng() >> (64 - bits)) | (1ULL << (bits - 1)));
  for (const std::uint64_t x : xs) {
    const int width = 64 - std::countl_zero(x);
    const auto truncated = [&](int keep) {
      const int drop = std::max(0, width - keep);
      return std::ldexp(static_cast<long double>(x >> drop), drop - 64);
    };
    ASSERT_EQ(static_cast<long double>(qmc::fixed_to_double(x)), truncated(53)) << x;
    ASSERT_EQ(static_cast<long double>(qmc::fixed_to_float(x)), truncated(24)) << x;
  }
}

TEST(Sequence, RandomisationsChangeThePointsAndDependOnTheSeed) {
  for (SequenceKind kind : all_kinds()) {
    if (!qmc::sequence_info(kind).randomised) continue;
    const auto a = make(kind, 8, 1), b = make(kind, 8, 2);
    std::size_t same = 0, total = 0;
    for (std::uint64_t i = 1; i < 256; ++i)
      for (std::uint32_t j = 0; j < 8; ++j, ++total) same += a.sample(i, j) == b.sample(i, j);
    EXPECT_EQ(same, 0u) << name(kind);
    EXPECT_EQ(make(kind, 8, 1).sample(77, 5), a.sample(77, 5)) << "deterministic per seed: " << name(kind);
  }
  // A scrambled point differs from the unscrambled one.
  const auto plain = make(SequenceKind::Sobol, 4), owen = make(SequenceKind::SobolOwen, 4, 1);
  EXPECT_NE(plain.sample(0, 0), owen.sample(0, 0));
}

TEST(Sequence, ScrambledImagesOfOnePointAreUniformOverSeeds) {
  // The first point over 4096 seeds, in 16 bins: a chi-square statistic with 15 degrees of
  // freedom. Its 1-in-10^6 quantile is about 51; the seeds are fixed, so the test is
  // deterministic, and a broken hash (e.g. keys that ignore the seed) gives thousands.
  for (SequenceKind kind : all_kinds()) {
    if (!qmc::sequence_info(kind).randomised) continue;
    for (std::uint32_t j : {0u, 1u, 5u}) {
      std::array<int, 16> bins{};
      for (std::uint64_t seed = 0; seed < 4096; ++seed) {
        const auto seq = make(kind, 6, seed);
        ++bins[static_cast<std::size_t>(seq.sample(3, j) * 16)];
      }
      double chi2 = 0;
      for (int c : bins) chi2 += (c - 256.0) * (c - 256.0) / 256.0;
      EXPECT_LT(chi2, 51.0) << name(kind) << " dim " << j;
    }
  }
}

TEST(Sequence, ClearErrors) {
  try {
    qmc::Sequence({.kind = SequenceKind::Sobol, .dims = 3668});
    FAIL();
  } catch (const qmc::QmcError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("3668"), std::string::npos) << what;
    EXPECT_NE(what.find("3667"), std::string::npos) << what;
    EXPECT_NE(what.find("padding"), std::string::npos) << what;
  }
  EXPECT_THROW(qmc::Sequence({.kind = SequenceKind::Halton, .dims = 0}), qmc::QmcError);
  EXPECT_THROW(qmc::Sequence({.kind = SequenceKind::Halton, .dims = 100001}), qmc::QmcError);
  const auto seq = make(SequenceKind::Halton, 4);
  EXPECT_THROW(seq.sample(0, 4), qmc::QmcError);
  std::vector<double> too_many(5);
  EXPECT_THROW(seq.point(0, too_many), qmc::QmcError);
  try {
    qmc::parse_sequence("sobl");
    FAIL();
  } catch (const qmc::QmcError& e) {
    EXPECT_NE(std::string(e.what()).find("sobol-owen"), std::string::npos);
  }
  EXPECT_EQ(qmc::parse_sequence("faure-perm"), SequenceKind::FaurePerm);
  EXPECT_THROW(qmc::parse_padding("zeros"), qmc::QmcError);
}

TEST(Sequence, ANativeLimitPadsTheDimensionsPastIt) {
  // Sobol's first 20 dimensions as they are, the rest scrambled pairs: point 0 is all
  // zeros only in the native ones.
  const qmc::Sequence limited(
      {.kind = SequenceKind::Sobol, .dims = 108, .padding = qmc::Padding::ScrambledSobol, .native_limit = 20});
  const auto plain = make(SequenceKind::Sobol, 108);
  EXPECT_EQ(limited.native_dims(), 20u);
  EXPECT_EQ(qmc::native_dimensions(limited.options()), 20u);
  std::vector<double> p(108);
  for (std::uint64_t i = 0; i < 256; ++i) {
    limited.point(i, p);
    for (std::uint32_t j = 0; j < 20; ++j) ASSERT_EQ(p[j], plain.sample(i, j)) << i << " " << j;
    for (std::uint32_t j = 20; j < 108; ++j) ASSERT_EQ(p[j], limited.sample(i, j));
  }
  limited.point(0, p);
  int zeros = 0;
  for (std::uint32_t j = 20; j < 108; ++j) zeros += p[j] == 0.0;
  EXPECT_EQ(zeros, 0);
  // The padding is the same as past the kind's own limit: pair k of the padding, wherever it starts.
  const qmc::Sequence wide({.kind = SequenceKind::Sobol, .dims = 3667 + 88, .padding = qmc::Padding::ScrambledSobol});
  for (std::uint64_t i = 0; i < 64; ++i)
    for (std::uint32_t k = 0; k < 88; ++k) ASSERT_EQ(limited.sample(i, 20 + k), wide.sample(i, 3667 + k));
  // The seed keys the padding; a limit past the kind's own, or past dims, changes nothing.
  EXPECT_TRUE(qmc::seed_changes_points(limited.options()));
  EXPECT_EQ(qmc::native_dimensions({.kind = SequenceKind::Sobol, .dims = 108, .native_limit = 5000}), 108u);
  EXPECT_EQ(qmc::native_dimensions({.kind = SequenceKind::Sobol, .dims = 5000, .native_limit = 4000}), 3667u);
  // Without a padding the dimensions past the limit are refused, naming the limit.
  try {
    qmc::Sequence({.kind = SequenceKind::Sobol, .dims = 108, .native_limit = 20});
    FAIL() << "no padding past a native limit";
  } catch (const qmc::QmcError& e) {
    EXPECT_NE(std::string(e.what()).find("at most 20 are native here"), std::string::npos) << e.what();
  }
}

TEST(Sequence, PaddingServesDimensionsPastTheLimit) {
  const qmc::Sequence padded({.kind = SequenceKind::Sobol, .dims = 5000, .padding = qmc::Padding::ScrambledSobol});
  const auto plain = make(SequenceKind::Sobol, 3667);
  EXPECT_EQ(padded.native_dims(), 3667u);
  std::vector<double> p(5000);
  for (std::uint64_t i = 0; i < 64; ++i) {
    padded.point(i, p);
    for (std::uint32_t j = 0; j < 3667; j += 97) ASSERT_EQ(p[j], plain.sample(i, j));
    for (std::uint32_t j = 3667; j < 5000; ++j) {
      ASSERT_GE(p[j], 0.0);
      ASSERT_LT(p[j], 1.0);
    }
  }
  // Pairs are independently randomised: two pairs differ.
  EXPECT_NE(padded.sample(5, 3667), padded.sample(5, 3669));
  // Not a wrap: at 13810 dimensions (the walk of rho = 0.999, M = 6903) no padded column
  // repeats the native column 3667 before it, and each padded column's first 256 points
  // put one point in each interval of 1/256 (each pair is a (0,2)-sequence).
  const qmc::Sequence walk({.kind = SequenceKind::Sobol, .dims = 13810, .padding = qmc::Padding::ScrambledSobol});
  for (std::uint32_t j = 3667; j < 13810; j += 331) {
    bool same = true;
    std::vector<int> strata(256, 0);
    for (std::uint64_t i = 0; i < 256; ++i) {
      same = same && walk.sample(i, j) == walk.sample(i, j - 3667);
      ++strata[static_cast<std::size_t>(walk.sample(i, j) * 256)];
    }
    EXPECT_FALSE(same) << j;
    EXPECT_EQ(*std::max_element(strata.begin(), strata.end()), 1) << j;
  }
  // A very high dimension (roulette-free walks of thousands of bounces) works for any kind.
  const qmc::Sequence faure(
      {.kind = SequenceKind::FaureOwen, .dims = 200001, .seed = 4, .padding = qmc::Padding::ScrambledSobol});
  EXPECT_LT(faure.sample(123, 200000), 1.0);
}
