#pragma once
// Error estimates from R independently randomised replicates of the particle pass (beyond
// the paper): the replicates' mean is the estimate, and their spread gives a Student-t
// confidence interval per triangle, summarised over the scene weighted by area.

#include <vector>

#include "qmcrad/scene/scene.hpp"

namespace qmcrad::solver {

/// The two-sided 95% quantile of Student's t with nu degrees of freedom (nu >= 1).
double student_t_975(unsigned nu);

struct ReplicateEstimate {
  std::vector<scene::Color> mean;  ///< per triangle, the replicates' mean reflected radiance
  /// Area-weighted 95% half-width: sum_k |A_k| t s_k / sqrt(R) over sum_k |A_k| |mean_k|,
  /// s_k the replicates' standard deviation (Euclidean over RGB).
  double relative_half_width = 0;
  double half_width = 0;  ///< the numerator over sum_k |A_k|: an absolute radiance
};

/// replicates[r][k]: reflected radiance of triangle k in replicate r (R >= 2).
ReplicateEstimate estimate_from_replicates(const scene::Scene& scene, const std::vector<std::vector<scene::Color>>& replicates);

}  // namespace qmcrad::solver
