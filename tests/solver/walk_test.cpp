#include "qmcrad/solver/walk.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <random>
#include <stdexcept>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "../../libsolver/src/sampling.hpp"  // internal: the walk's samplers

namespace sc = qmcrad::scene;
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

// The particle pass's directions two at a time (SSE2 lanes) are bitwise the scalar ones:
// normals of every sign (the frame's two branches, n.z = -0), every quadrant of phi, u
// at 0 and just below 1.
TEST(Walk, PairedCosineDirectionsAreBitwiseTheScalarOnes) {
  namespace d = qmcrad::solver::detail;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u01(0, 1);
  std::vector<sc::Vec3> normals{{0, 0, 1}, {0, 0, -1}, {1, 0, 0}, {0, -1, 0}, {0, 0, -0.0}};
  for (int k = 0; k < 2000; ++k) normals.push_back(d::normalized({u01(rng) - 0.5, u01(rng) - 0.5, u01(rng) - 0.5}));
  std::vector<double> us{0.0, 0.125, 0.25, 0.375, 0.5, 0.625, 0.75, 0.875, 0x1.fffffffffffffp-1};
  for (int k = 0; k < 200; ++k) us.push_back(u01(rng));
  std::size_t checked = 0;
  for (std::size_t a = 0; a + 1 < normals.size(); a += 2)
    for (std::size_t b = 0; b < us.size(); b += 3) {
      const sc::Vec3 n[2] = {normals[a], normals[a + 1]};
      const double u1[2] = {us[b], us[(b + 1) % us.size()]}, u2[2] = {us[(b + 2) % us.size()], us[(b + 5) % us.size()]};
      sc::Vec3 out[2];
      d::cosine_directions(n, u1, u2, out);
      for (int k = 0; k < 2; ++k) {
        const sc::Vec3 want = d::cosine_direction(n[k], u1[k], u2[k]);
        ASSERT_EQ(std::bit_cast<std::uint64_t>(out[k].x), std::bit_cast<std::uint64_t>(want.x)) << a << " " << b << " " << k;
        ASSERT_EQ(std::bit_cast<std::uint64_t>(out[k].y), std::bit_cast<std::uint64_t>(want.y)) << a << " " << b << " " << k;
        ASSERT_EQ(std::bit_cast<std::uint64_t>(out[k].z), std::bit_cast<std::uint64_t>(want.z)) << a << " " << b << " " << k;
        ++checked;
      }
    }
  EXPECT_GT(checked, 100000u);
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
