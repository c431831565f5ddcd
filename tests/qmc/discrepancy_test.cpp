#include "qmcrad/qmc/discrepancy.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "qmcrad/qmc/error.hpp"
#include "qmcrad/qmc/sequence.hpp"

namespace qmc = qmcrad::qmc;

namespace {

std::vector<double> points(qmc::SequenceKind kind, std::uint32_t dims, std::uint64_t n) {
  const qmc::Sequence seq({.kind = kind, .dims = dims});
  std::vector<double> all(n * dims);
  for (std::uint64_t i = 0; i < n; ++i) seq.point(i, std::span(all.data() + i * dims, dims));
  return all;
}

}  // namespace

TEST(StarDiscrepancy, VanDerCorputIsOneOverN) {
  for (unsigned m = 0; m <= 10; ++m) {
    const std::uint64_t n = 1ULL << m;
    EXPECT_DOUBLE_EQ(qmc::star_discrepancy(points(qmc::SequenceKind::Sobol, 1, n), 1), 1.0 / static_cast<double>(n));
  }
}

TEST(StarDiscrepancy, Sobol2DKnownValues) {
  EXPECT_DOUBLE_EQ(qmc::star_discrepancy(points(qmc::SequenceKind::Sobol, 2, 8), 2), 5.0 / 16.0);
  EXPECT_DOUBLE_EQ(qmc::star_discrepancy(points(qmc::SequenceKind::Sobol, 2, 16), 2), 11.0 / 64.0);
}

TEST(StarDiscrepancy, SinglePointInTwoDimensions) {
  // One point (a, b): boxes missing it reach volume max(a, b); boxes holding it shrink to
  // volume ab, so D* = max(a, b, 1 - ab). Boxes [0,1) x [0,e) hold a point with b = 0 at
  // any e, so such a point has D* = 1.
  for (auto [a, b] : {std::pair{0.5, 0.5}, {0.9, 0.2}, {0.1, 0.3}, {0.0, 0.0}, {0.7, 0.0}})
    EXPECT_DOUBLE_EQ(qmc::star_discrepancy(std::vector<double>{a, b}, 2), std::max({a, b, 1 - a * b})) << a << "," << b;
}

TEST(StarDiscrepancy, RefusesTooLargeProblemsAndBadPoints) {
  EXPECT_THROW(qmc::star_discrepancy(points(qmc::SequenceKind::Sobol, 4, 1024), 4), qmc::QmcError);
  EXPECT_THROW(qmc::star_discrepancy(std::vector<double>{0.1, 0.2, 0.3}, 2), qmc::QmcError);
  EXPECT_THROW(qmc::star_discrepancy(std::vector<double>{0.1, std::nan("")}, 2), qmc::QmcError);
  EXPECT_THROW(qmc::l2_star_discrepancy(std::vector<double>{}, 2), qmc::QmcError);
  EXPECT_THROW(qmc::l2_star_discrepancy(std::vector<double>{1.5}, 1), qmc::QmcError);
}

TEST(L2StarDiscrepancy, KnownValues) {
  // The reference values are given to 8 digits; 5e-9 is half a unit of the last one.
  EXPECT_NEAR(qmc::l2_star_discrepancy(points(qmc::SequenceKind::Sobol, 2, 8), 2), 0.10465381, 5e-9);
  EXPECT_NEAR(qmc::l2_star_discrepancy(points(qmc::SequenceKind::Sobol, 2, 16), 2), 0.04776623, 5e-9);
  // scipy.stats.qmc.discrepancy(Halton(d=5, scramble=False).random(300), method="L2-star")
  // (scipy 1.10, an independent implementation) gives 0.006369416490445...; 1e-15 allows
  // for the order of summation.
  EXPECT_NEAR(qmc::l2_star_discrepancy(points(qmc::SequenceKind::Halton, 5, 300), 5), 0.0063694164904453, 1e-15);
  // One point x in 1-D: T^2 = 1/3 - x + x^2 (Warnock's formula by hand); 1e-15 is a few ulp.
  for (double x : {0.0, 0.25, 0.5, 0.9})
    EXPECT_NEAR(qmc::l2_star_discrepancy(std::vector<double>{x}, 1), std::sqrt(1.0 / 3.0 - x + x * x), 1e-15);
}

TEST(L2StarDiscrepancy, LowDiscrepancyBeatsRandomAndDecreases) {
  const double sobol_small = qmc::l2_star_discrepancy(points(qmc::SequenceKind::Sobol, 4, 256), 4);
  const double sobol_large = qmc::l2_star_discrepancy(points(qmc::SequenceKind::Sobol, 4, 4096), 4);
  const double random_large = qmc::l2_star_discrepancy(points(qmc::SequenceKind::Random, 4, 4096), 4);
  EXPECT_LT(sobol_large, sobol_small / 8);   // roughly N^-1 (log N)^2 against 16x more points
  EXPECT_LT(sobol_large, random_large / 4);  // random: about N^-1/2
}
