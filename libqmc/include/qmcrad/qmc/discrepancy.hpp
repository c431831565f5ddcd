#pragma once
// Discrepancies of a point set P of N points in [0,1)^s, given row-major (point k has
// coordinates points[k*s .. k*s + s-1]).

#include <cstddef>
#include <span>

namespace qmcrad::qmc {

/// L2-star discrepancy by Warnock's formula, exact up to rounding, any s, O(N^2 s):
///   T^2 = 3^-s - 2^(1-s)/N sum_k prod_d (1 - x_kd^2)
///         + 1/N^2 sum_k sum_l prod_d (1 - max(x_kd, x_ld)).
/// Sums are compensated (Neumaier) so the cancellation of the three terms stays accurate.
double l2_star_discrepancy(std::span<const double> points, std::size_t dims);

/// The exact star discrepancy D*_N = sup over anchored boxes [0, y) of
/// |#(P in box)/N - vol(box)|, by enumerating the critical boxes whose corners lie on the
/// grid of point coordinates (and 1): closed and open boxes on that grid attain the
/// supremum. Cost O(N^(s+1) s): meant for small sets in low dimensions; throws QmcError
/// when (N+1)^s * N exceeds kStarDiscrepancyBudget. s = 1 uses the closed form
/// 1/(2N) + max_k |x_(k) - (2k-1)/(2N)|.
double star_discrepancy(std::span<const double> points, std::size_t dims);

inline constexpr double kStarDiscrepancyBudget = 4e9;

}  // namespace qmcrad::qmc
