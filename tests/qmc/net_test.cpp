// Net properties, checked on exact digits (Sequence::digits), never on rounded doubles:
// every b-adic elementary box of volume b^-m holds exactly one point of each aligned block
// of b^m points, [t b^m, (t+1) b^m). Scrambles (nested or per digit) must keep this.

#include <cstdlib>
#include <functional>
#include <map>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "qmcrad/qmc/hilbert.hpp"
#include "qmcrad/qmc/sequence.hpp"

namespace qmc = qmcrad::qmc;
using qmc::SequenceKind;

namespace {

std::uint64_t ipow(std::uint64_t b, unsigned e) {
  std::uint64_t r = 1;
  while (e--) r *= b;
  return r;
}

// Calls f(k) for every split k_0 + ... + k_{s-1} = m.
void for_each_split(unsigned m, unsigned s, const std::function<void(const std::vector<unsigned>&)>& f) {
  std::vector<unsigned> k(s, 0);
  std::function<void(unsigned, unsigned)> rec = [&](unsigned d, unsigned left) {
    if (d == s - 1) {
      k[d] = left;
      f(k);
      return;
    }
    for (unsigned v = 0; v <= left; ++v) {
      k[d] = v;
      rec(d + 1, left - v);
    }
  };
  rec(0, m);
}

// Checks the (0, m, s)-net property of points [first, first + b^m) in dimensions dims.
::testing::AssertionResult is_net(const qmc::Sequence& seq, std::vector<std::uint32_t> dims, unsigned m, std::uint64_t first) {
  const std::uint32_t b = seq.base(dims[0]);
  const std::uint64_t n = ipow(b, m);
  std::vector<std::vector<std::uint32_t>> digits(n * dims.size(), std::vector<std::uint32_t>(m));
  for (std::uint64_t i = 0; i < n; ++i)
    for (std::size_t d = 0; d < dims.size(); ++d) seq.digits(first + i, dims[d], digits[i * dims.size() + d]);
  std::string failure;
  for_each_split(m, static_cast<unsigned>(dims.size()), [&](const std::vector<unsigned>& k) {
    if (!failure.empty()) return;
    std::vector<int> count(n, 0);
    for (std::uint64_t i = 0; i < n; ++i) {
      std::uint64_t box = 0;
      for (std::size_t d = 0; d < dims.size(); ++d)
        for (unsigned r = 0; r < k[d]; ++r) box = box * b + digits[i * dims.size() + d][r];
      if (++count[box] > 1) {
        failure = "two points in one box, split";
        for (unsigned v : k) failure += " " + std::to_string(v);
        return;
      }
    }
  });
  if (!failure.empty()) return ::testing::AssertionFailure() << failure << " (m = " << m << ", first = " << first << ")";
  return ::testing::AssertionSuccess();
}

}  // namespace

TEST(Nets, SobolFirstTwoDimensionsAre0m2Nets) {
  for (SequenceKind kind : {SequenceKind::Sobol, SequenceKind::SobolOwen, SequenceKind::SobolShift})
    for (std::uint64_t seed : {1u, 2u})
      for (unsigned m = 0; m <= 11; ++m)
        for (std::uint64_t t : {0u, 1u, 7u}) {
          const qmc::Sequence seq({.kind = kind, .dims = 2, .seed = seed});
          EXPECT_TRUE(is_net(seq, {0, 1}, m, t << m)) << qmc::sequence_info(kind).name << " seed " << seed;
        }
}

TEST(Nets, SobolHigherPairsAreNotAllNets) {
  // A control: the check can fail. Sobol dimensions 2 and 3 are not a (0,m,2)-net at m = 6
  // for every split (their t-value is above 0).
  const qmc::Sequence seq({.kind = SequenceKind::Sobol, .dims = 4});
  bool all = true;
  for (unsigned m = 2; m <= 8; ++m) all = all && is_net(seq, {2, 3}, m, 0);
  EXPECT_FALSE(all);
}

TEST(Nets, FaureIsA0sSequenceInBaseB) {
  for (SequenceKind kind : {SequenceKind::Faure, SequenceKind::FaurePerm, SequenceKind::FaureOwen}) {
    const qmc::Sequence s3({.kind = kind, .dims = 3, .seed = 11});
    for (unsigned m = 0; m <= 4; ++m)
      for (std::uint64_t t : {0u, 1u, 2u}) EXPECT_TRUE(is_net(s3, {0, 1, 2}, m, t * ipow(3, m)));
    const qmc::Sequence s5({.kind = kind, .dims = 5, .seed = 12});
    for (unsigned m = 0; m <= 3; ++m) EXPECT_TRUE(is_net(s5, {0, 1, 2, 3, 4}, m, 2 * ipow(5, m)));
  }
}

TEST(Nets, HaltonCoordinatesAreStratifiedInTheirBase) {
  // Each Halton coordinate alone is a (0,1)-sequence in its base: b^m consecutive aligned
  // points fall one in each interval of length b^-m. Scrambles keep it.
  for (SequenceKind kind : {SequenceKind::Halton, SequenceKind::HaltonPerm, SequenceKind::HaltonOwen})
    for (std::uint32_t j = 0; j < 6; ++j) {
      const qmc::Sequence seq({.kind = kind, .dims = 6, .seed = 5});
      const unsigned max_m = seq.base(j) < 8 ? 4 : 2;
      for (unsigned m = 0; m <= max_m; ++m) EXPECT_TRUE(is_net(seq, {j}, m, 3 * ipow(seq.base(j), m)));
    }
}

TEST(Nets, PaddedPairsAre0m2Nets) {
  const qmc::Sequence seq({.kind = SequenceKind::Halton, .dims = 100004, .seed = 9, .padding = qmc::Padding::ScrambledSobol});
  for (unsigned m = 0; m <= 10; ++m)
    for (std::uint64_t t : {0u, 3u}) {
      EXPECT_TRUE(is_net(seq, {100000, 100001}, m, t << m));
      EXPECT_TRUE(is_net(seq, {100002, 100003}, m, t << m));
    }
}

TEST(Nets, ScrambledDigitsMatchTheSampledValue) {
  // The digit view and the double view are one point.
  for (SequenceKind kind : {SequenceKind::HaltonOwen, SequenceKind::FaurePerm, SequenceKind::FaureOwen, SequenceKind::SobolOwen,
                            SequenceKind::HaltonPerm}) {
    const qmc::Sequence seq({.kind = kind, .dims = 4, .seed = 8});
    for (std::uint64_t i = 0; i < 200; ++i)
      for (std::uint32_t j = 0; j < 4; ++j) {
        std::vector<std::uint32_t> d(6);
        seq.digits(i, j, d);
        double v = 0, scale = 1;
        for (std::uint32_t digit : d) v += digit * (scale /= seq.base(j));
        ASSERT_GE(seq.sample(i, j), v - 1e-12);
        ASSERT_LT(seq.sample(i, j), v + scale + 1e-12);
      }
  }
}

TEST(Hilbert, EveryCellOnceAndNeighboursInTurn) {
  // 2^3 x 2^3 cells: each index once, and consecutive indices are side-neighbouring cells
  // (what array-RQMC's sort relies on: states close along the curve are close on the square).
  constexpr unsigned kBits = 3;
  constexpr int kSide = 1 << kBits;
  std::vector<std::pair<int, int>> cell_of(kSide * kSide, {-1, -1});
  for (int i = 0; i < kSide; ++i)
    for (int j = 0; j < kSide; ++j) {
      // The cell's centre, as a coordinate in [0, 1] the function maps back to cell (i, j).
      const std::uint64_t d = qmcrad::qmc::hilbert_index(i / double(kSide - 1), j / double(kSide - 1), kBits);
      ASSERT_LT(d, std::uint64_t{kSide * kSide});
      ASSERT_EQ(cell_of[d].first, -1) << d;
      cell_of[d] = {i, j};
    }
  for (std::size_t d = 1; d < cell_of.size(); ++d)
    EXPECT_EQ(std::abs(cell_of[d].first - cell_of[d - 1].first) + std::abs(cell_of[d].second - cell_of[d - 1].second), 1) << d;
  // Outside [0, 1] clamps to the border cells.
  EXPECT_EQ(qmcrad::qmc::hilbert_index(-1, -1, kBits), qmcrad::qmc::hilbert_index(0, 0, kBits));
  EXPECT_EQ(qmcrad::qmc::hilbert_index(2, 0, kBits), qmcrad::qmc::hilbert_index(1, 0, kBits));
  // Which of the curve's turnings: the element layout's order, and so its results, depend
  // on it (x along a row, rows from y = 0): up the left half, down the right.
  const std::uint64_t want[16] = {0, 1, 14, 15, 3, 2, 13, 12, 4, 7, 8, 11, 5, 6, 9, 10};
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) EXPECT_EQ(qmcrad::qmc::hilbert_index(i / 3.0, j / 3.0, 2), want[4 * j + i]) << i << " " << j;
}
