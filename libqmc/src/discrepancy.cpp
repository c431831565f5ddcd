#include "qmcrad/qmc/discrepancy.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "qmcrad/qmc/error.hpp"

namespace qmcrad::qmc {

namespace {

// Neumaier's compensated sum.
class Sum {
 public:
  void add(double x) {
    const double t = s_ + x;
    c_ += std::abs(s_) >= std::abs(x) ? (s_ - t) + x : (x - t) + s_;
    s_ = t;
  }
  double value() const { return s_ + c_; }

 private:
  double s_ = 0, c_ = 0;
};

std::size_t check(std::span<const double> points, std::size_t dims, const char* what) {
  if (dims == 0) throw QmcError(std::string(what) + ": dims must be at least 1");
  if (points.empty() || points.size() % dims != 0)
    throw QmcError(std::string(what) + ": " + std::to_string(points.size()) + " values do not form points of " +
                   std::to_string(dims) + " dimensions");
  for (double x : points)
    if (!(x >= 0.0 && x <= 1.0)) throw QmcError(std::string(what) + ": coordinate " + std::to_string(x) + " is outside [0, 1]");
  return points.size() / dims;
}

}  // namespace

double l2_star_discrepancy(std::span<const double> points, std::size_t dims) {
  const std::size_t n = check(points, dims, "l2-star discrepancy");
  const double nd = static_cast<double>(n);
  Sum single;
  for (std::size_t k = 0; k < n; ++k) {
    double prod = 1;
    for (std::size_t d = 0; d < dims; ++d) prod *= 1.0 - points[k * dims + d] * points[k * dims + d];
    single.add(prod);
  }
  Sum pairs;
  for (std::size_t k = 0; k < n; ++k) {
    pairs.add([&] {
      double diag = 1;
      for (std::size_t d = 0; d < dims; ++d) diag *= 1.0 - points[k * dims + d];
      return diag;
    }());
    for (std::size_t l = k + 1; l < n; ++l) {
      double prod = 1;
      for (std::size_t d = 0; d < dims; ++d) prod *= 1.0 - std::max(points[k * dims + d], points[l * dims + d]);
      pairs.add(2 * prod);  // the (k, l) and (l, k) terms
    }
  }
  const double s = static_cast<double>(dims);
  Sum t2;
  t2.add(std::pow(3.0, -s));
  t2.add(-std::pow(2.0, 1.0 - s) / nd * single.value());
  t2.add(pairs.value() / (nd * nd));
  return std::sqrt(std::max(0.0, t2.value()));
}

double star_discrepancy(std::span<const double> points, std::size_t dims) {
  const std::size_t n = check(points, dims, "star discrepancy");
  const double nd = static_cast<double>(n);
  if (dims == 1) {
    std::vector<double> x(points.begin(), points.end());
    std::sort(x.begin(), x.end());
    double worst = 0;
    for (std::size_t k = 0; k < n; ++k)
      worst = std::max(worst, std::abs(x[k] - (2.0 * static_cast<double>(k) + 1.0) / (2.0 * nd)));
    return 1.0 / (2.0 * nd) + worst;
  }
  const double cost = std::pow(nd + 1.0, static_cast<double>(dims)) * nd;
  if (cost > kStarDiscrepancyBudget)
    throw QmcError("star discrepancy: " + std::to_string(n) + " points in " + std::to_string(dims) + " dimensions need about " +
                   std::to_string(cost) + " operations, more than the budget of " + std::to_string(kStarDiscrepancyBudget) +
                   " (use l2star)");
  // Grid per dimension: the distinct coordinates and 1.
  std::vector<std::vector<double>> grid(dims);
  for (std::size_t d = 0; d < dims; ++d) {
    for (std::size_t k = 0; k < n; ++k) grid[d].push_back(points[k * dims + d]);
    grid[d].push_back(1.0);
    std::sort(grid[d].begin(), grid[d].end());
    grid[d].erase(std::unique(grid[d].begin(), grid[d].end()), grid[d].end());
  }
  std::vector<std::size_t> idx(dims, 0);
  double worst = 0;
  for (;;) {
    double volume = 1;
    for (std::size_t d = 0; d < dims; ++d) volume *= grid[d][idx[d]];
    std::size_t open = 0, closed = 0;  // points with x < y in every dimension / x <= y
    for (std::size_t k = 0; k < n; ++k) {
      bool in_open = true, in_closed = true;
      for (std::size_t d = 0; d < dims && in_closed; ++d) {
        const double x = points[k * dims + d], y = grid[d][idx[d]];
        in_open = in_open && x < y;
        in_closed = x <= y;
      }
      open += in_open;
      closed += in_closed;
    }
    worst = std::max({worst, volume - static_cast<double>(open) / nd, static_cast<double>(closed) / nd - volume});
    std::size_t d = 0;
    while (d < dims && ++idx[d] == grid[d].size()) idx[d++] = 0;
    if (d == dims) break;
  }
  return worst;
}

}  // namespace qmcrad::qmc
