// The one rule by which the passes sample a cumulative table (cumulative_table.hpp): the
// first interval whose cdf exceeds the value, never an empty one, never past the end, and
// the uniform rescaled inside it.
#include "../../libsolver/src/cumulative_table.hpp"  // internal: the table sampler

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace sv = qmcrad::solver;

namespace {

std::vector<double> cumulative(const std::vector<double>& weights) {
  std::vector<double> cdf;
  double sum = 0;
  for (const double w : weights) cdf.push_back(sum += w);
  return cdf;
}

TEST(CumulativeTable, ThePickIsTheIntervalHoldingTheValue) {
  const std::vector<double> cdf = cumulative({0.5, 2, 0.25, 1.25});
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u01(0, 1);
  for (int i = 0; i < 10000; ++i) {
    const double u = u01(rng), v = u * cdf.back();
    const sv::detail::TablePick p = sv::detail::pick_interval(cdf, u);
    const double lo = p.index ? cdf[p.index - 1] : 0.0;
    ASSERT_LE(lo, v);
    ASSERT_LT(v, cdf[p.index]);
    EXPECT_DOUBLE_EQ(p.probability, (cdf[p.index] - lo) / cdf.back());
    EXPECT_NEAR(p.u, (v - lo) / (cdf[p.index] - lo), 1e-12);
    EXPECT_GE(p.u, 0.0);
    EXPECT_LT(p.u, 1.0);
  }
}

TEST(CumulativeTable, NeverAnEmptyIntervalNorOnePastTheEnd) {
  // Empty intervals first, between and last: a value on an interval's top, and the table's
  // end (u rounding to 1), fall in the non-empty interval below.
  const std::vector<double> cdf = cumulative({0, 1, 0, 0, 2, 0, 0});
  for (const double u : {0.0, 1.0 / 3, 1.0, std::nextafter(1.0, 0.0)}) {
    const sv::detail::TablePick p = sv::detail::pick_interval(cdf, u);
    EXPECT_GT(p.probability, 0) << u;
    EXPECT_TRUE(p.index == 1 || p.index == 4) << u;
    EXPECT_LT(p.u, 1.0);
  }
  EXPECT_EQ(sv::detail::pick_interval(cdf, 0.0).index, 1u);
  EXPECT_EQ(sv::detail::pick_interval(cdf, 1.0 / 3).index, 4u);  // v = 1: the top of interval 1, the start of 4
  EXPECT_EQ(sv::detail::pick_interval(cdf, 1.0).index, 4u);      // v = the total: the last non-empty
  // A search's answer settled the same way: past the end, onto the last non-empty one.
  auto at = [&](std::size_t i) { return cdf[i]; };
  EXPECT_EQ(sv::detail::settle_interval(cdf.size(), cdf.size(), at), 4u);
  EXPECT_EQ(sv::detail::settle_interval(3, cdf.size(), at), 1u);
  EXPECT_EQ(sv::detail::settle_interval(4, cdf.size(), at), 4u);
}

TEST(CumulativeTable, AStratifiedUniformStratifiesTheIntervalAndThePointInIt) {
  // n equally spaced u over a table: each interval gets its share of them, and inside it
  // their rescaled values are equally spaced too (the point's coordinate stays stratified).
  const std::vector<double> cdf = cumulative({1, 3});
  const int n = 400;
  std::vector<double> second;
  for (int i = 0; i < n; ++i) {
    const sv::detail::TablePick p = sv::detail::pick_interval(cdf, (i + 0.5) / n);
    if (p.index == 1) second.push_back(p.u);
  }
  ASSERT_EQ(second.size(), 300u);
  for (std::size_t k = 0; k < second.size(); ++k) EXPECT_NEAR(second[k], (static_cast<double>(k) + 0.5) / 300, 1e-12);
}

}  // namespace
