#pragma once
// Choosing an interval of a cumulative table (internal): the one rule by which every table
// of the passes is sampled (the particle pass's power table, the light rules' tables, a
// luminaire's cells). Interval k of n is [cdf(k - 1), cdf(k)) (cdf(-1) = 0), the cdf
// non-decreasing with a positive last entry. A value v in [0, cdf(n - 1)] falls in the
// first interval whose cdf exceeds it, but never one past the end and never an empty one:
// v rounding onto the table's end (u just below 1 times the total) or onto an interval's
// top, with empty intervals above it, is taken by the nearest non-empty interval below.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>

namespace qmcrad::solver::detail {

// The interval of v once a search found k, the first index whose cdf exceeds v (n when
// none does): clamped to the last, then moved down past empty intervals. cdf(i) reads entry i.
template <class Cdf>
std::size_t settle_interval(std::size_t k, std::size_t n, Cdf&& cdf) {
  k = std::min(k, n - 1);
  while (k > 0 && !(cdf(k) > cdf(k - 1))) --k;
  return k;
}

// v's place in its interval [lo, lo + width), rescaled to [0, 1): a stratified u then
// stratifies the choice of interval and the point chosen inside it together.
inline double rescaled(double v, double lo, double width) { return std::clamp((v - lo) / width, 0.0, std::nextafter(1.0, 0.0)); }

struct TablePick {
  std::uint32_t index;  // the interval
  double probability;   // its width over the total
  double u;             // the uniform rescaled inside it
};

// The interval of table cdf (cumulative, its last entry > 0) that u uniform in [0, 1)
// chooses, by binary search.
inline TablePick pick_interval(std::span<const double> cdf, double u) {
  const double total = cdf.back(), v = u * total;
  const auto first = static_cast<std::size_t>(std::upper_bound(cdf.begin(), cdf.end(), v) - cdf.begin());
  const std::size_t k = settle_interval(first, cdf.size(), [&](std::size_t i) { return cdf[i]; });
  const double lo = k ? cdf[k - 1] : 0.0, width = cdf[k] - lo;
  return {static_cast<std::uint32_t>(k), width / total, rescaled(v, lo, width)};
}

}  // namespace qmcrad::solver::detail
