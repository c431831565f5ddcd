#include "qmcrad/solver/walk.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace sv = qmcrad::solver;

TEST(Walk, DimensionsPerPath) {
  EXPECT_EQ(sv::walk_dimensions(0), 4u);
  EXPECT_EQ(sv::walk_dimensions(29), 62u);  // the paper's analytic setting
}

TEST(Walk, DefaultBouncesIsTheSmallestMBelowTheTolerance) {
  for (double rho : {0.01, 0.5, 0.7, 0.9, 0.99, 0.999}) {
    for (double tol : {1e-2, 1e-3, 1e-6}) {
      const std::uint32_t m = sv::default_bounces(rho, tol);
      EXPECT_LT(std::pow(rho, m + 2.0), tol) << rho << " " << tol;
      if (m > 0) {
        EXPECT_GE(std::pow(rho, m + 1.0), tol) << rho << " " << tol;
      }
    }
  }
  EXPECT_EQ(sv::default_bounces(0.5, 1e-3), 8u);  // 0.5^10 = 9.8e-4 < 1e-3 <= 0.5^9
  EXPECT_EQ(sv::default_bounces(0.0), 0u);
  EXPECT_EQ(sv::default_bounces(0.999, 1e-3), 6903u);  // thousands: padding territory
}

TEST(Walk, RefusesReflectanceOneAndBadTolerances) {
  EXPECT_THROW(sv::default_bounces(1.0), std::invalid_argument);
  EXPECT_THROW(sv::default_bounces(-0.1), std::invalid_argument);
  EXPECT_THROW(sv::default_bounces(std::nan("")), std::invalid_argument);
  EXPECT_THROW(sv::default_bounces(0.5, 0.0), std::invalid_argument);
  EXPECT_THROW(sv::default_bounces(0.5, 1.0), std::invalid_argument);
}
