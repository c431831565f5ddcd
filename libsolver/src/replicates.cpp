#include "qmcrad/solver/replicates.hpp"

#include <cmath>
#include <stdexcept>

namespace qmcrad::solver {

double student_t_975(unsigned nu) {
  static constexpr double kTable[30] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
                                        2.201,  2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
                                        2.080,  2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
  if (nu == 0) throw std::invalid_argument("Student's t needs at least one degree of freedom");
  if (nu <= 30) return kTable[nu - 1];
  // Beyond the table: the normal quantile with the first-order correction (error < 0.002).
  return 1.959964 + 2.4 / static_cast<double>(nu);
}

ReplicateEstimate estimate_from_replicates(const scene::Scene& s, const std::vector<std::vector<scene::Color>>& rep) {
  const std::size_t r = rep.size();
  if (r < 2) throw std::invalid_argument("an error estimate needs at least 2 replicates");
  const std::size_t n = s.triangle_count();
  ReplicateEstimate e;
  e.mean.assign(n, {});
  const double t = student_t_975(static_cast<unsigned>(r - 1));
  double num = 0, den = 0, area = 0;
  for (std::size_t k = 0; k < n; ++k) {
    scene::Color m{};
    for (const auto& x : rep) m += x[k];
    m = m / static_cast<double>(r);
    double var = 0;
    for (const auto& x : rep) {
      const scene::Color d = x[k] - m;
      var += d.r * d.r + d.g * d.g + d.b * d.b;
    }
    var /= static_cast<double>(r - 1);
    e.mean[k] = m;
    num += s.area()[k] * t * std::sqrt(var / static_cast<double>(r));
    den += s.area()[k] * m.norm();
    area += s.area()[k];
  }
  e.relative_half_width = den > 0 ? num / den : 0;
  e.half_width = area > 0 ? num / area : 0;
  return e;
}

}  // namespace qmcrad::solver
