#pragma once
// A solution's errors, against the analytic solution or a reference solution.

#include <cstddef>

#include "qmcrad/solver/solution.hpp"

namespace qmcrad::solver {

/// The paper's errors over the K non-mirror triangles (elements: on the common refinement
/// of the two solutions' element meshes, K its pieces) (docs/ALGORITHM.md section 6), RGB as
/// the mean over the channels: delta_sigma = sum_k |L_k - L*_k|^2 / (3K), delta_sigma_w =
/// sum_k |L_k - L*_k|^2 |A_k| / (3K sum|A|), the area-weighted RMSE, and the largest
/// per-channel error with its triangle.
struct SolutionErrors {
  std::size_t triangles = 0;
  double delta_sigma = 0, delta_sigma_w = 0, rmse_area = 0, max_error = 0;
  std::size_t max_triangle = 0;
};

/// Against the exact L = L0 / (1 - rho) per channel of an analytic solution (reference
/// null), or against a reference solution of the same scene. Throws SolutionError when
/// the solution is not analytic, or the two are of different scenes.
SolutionErrors solution_errors(const Solution& solution, const Solution* reference);

}  // namespace qmcrad::solver
