#include "qmcrad/solver/walk.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <tuple>

#include "../../libsolver/src/sampling.hpp"  // internal: the walk's samplers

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

// The walk's own sin/cos of 2 pi u (sampling.hpp, the same bits on every machine) against
// libm in long double: within 1 ulp of 1 (2.3e-16) absolute, the quarter turns exact.
TEST(Walk, SinCosOfATurnIsWithinAnUlp) {
  double worst = 0;
  for (int k = 0; k <= 4096; ++k) {
    const double u = std::min(k / 4096.0, 0x1.fffffffffffffp-1);
    double s, c;
    qmcrad::solver::detail::sincos_2pi(u, s, c);
    const long double a = 2 * 3.14159265358979323846264338327950288L * static_cast<long double>(u);
    worst = std::max({worst, std::fabs(static_cast<double>(s - sinl(a))), std::fabs(static_cast<double>(c - cosl(a)))});
  }
  EXPECT_LE(worst, 2.3e-16);
  for (const auto& [u, es, ec] : {std::tuple{0.0, 0.0, 1.0}, {0.25, 1.0, 0.0}, {0.5, 0.0, -1.0}, {0.75, -1.0, 0.0}}) {
    double s, c;
    qmcrad::solver::detail::sincos_2pi(u, s, c);
    EXPECT_EQ(s, es);
    EXPECT_EQ(c, ec);
  }
}
