// A solution's errors against the analytic one or a reference (metrics.hpp).

#include "qmcrad/solver/metrics.hpp"

#include <algorithm>
#include <cmath>

namespace qmcrad::solver {

SolutionErrors solution_errors(const Solution& s, const Solution* ref) {
  if (!ref && !s.settings.analytic)
    throw SolutionError("the solution is not an analytic one (qmcrad-preprocess --analytic): give a reference solution");
  if (ref && (ref->fingerprint != s.fingerprint || ref->triangle_count() != s.triangle_count()))
    throw SolutionError("the two solutions are of different scenes");
  const double exact[3] = {s.settings.analytic_emission.r / (1 - s.settings.analytic_reflectance.r),
                           s.settings.analytic_emission.g / (1 - s.settings.analytic_reflectance.g),
                           s.settings.analytic_emission.b / (1 - s.settings.analytic_reflectance.b)};
  SolutionErrors e;
  double sq = 0, sq_area = 0, total_area = 0;
  // One piece: value L of s against R over area a (of triangle t).
  auto piece = [&](const scene::Color& L, const scene::Color& R, double a, std::size_t t) {
    const scene::Color diff = L - R;
    const double d[3] = {diff.r, diff.g, diff.b};
    const double d2 = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) / 3;
    sq += d2;
    sq_area += d2 * a;
    total_area += a;
    for (const double x : d)
      if (std::abs(x) > e.max_error) {
        e.max_error = std::abs(x);
        e.max_triangle = t;
      }
    ++e.triangles;
  };
  const std::vector<Element> mine = elements_of(s);
  auto mirror = [](const Solution& x, std::size_t i) { return i < x.mirror.size() && x.mirror[i]; };
  if (!ref) {
    for (std::size_t i = 0; i < mine.size(); ++i)
      if (!mirror(s, i))
        piece(s.emitted[i] + s.reflected[i], {exact[0], exact[1], exact[2]}, i < s.area.size() ? s.area[i] : 0, mine[i].triangle);
  } else {
    // On the common refinement: quadtree cells either nest or are disjoint, so walking
    // both element lists in order, each overlap is the smaller of the two cells.
    const std::vector<Element> theirs = elements_of(*ref);
    auto span = [](const Element& x) { return std::uint64_t{1} << (2u * (kMaxElementLevel - unsigned{x.level})); };
    std::size_t i = 0, j = 0;
    while (i < mine.size() && j < theirs.size()) {
      const Element &a = mine[i], &b = theirs[j];
      const bool a_finer = a.level >= b.level;
      const double area = (a_finer ? s.area[i] : ref->area[j]);
      if (!mirror(s, i)) piece(s.emitted[i] + s.reflected[i], ref->emitted[j] + ref->reflected[j], area, a.triangle);
      // Advance whichever ends first (both when they end together).
      const std::uint64_t end_a = (a.path << (2u * (kMaxElementLevel - unsigned{a.level}))) + span(a);
      const std::uint64_t end_b = (b.path << (2u * (kMaxElementLevel - unsigned{b.level}))) + span(b);
      if (end_a <= end_b) ++i;
      if (end_b <= end_a) ++j;
    }
  }
  if (e.triangles == 0) return e;
  const double k = static_cast<double>(e.triangles);
  e.delta_sigma = sq / k;
  e.delta_sigma_w = total_area > 0 ? sq_area / (k * total_area) : 0;
  e.rmse_area = total_area > 0 ? std::sqrt(sq_area / total_area) : 0;
  return e;
}

}  // namespace qmcrad::solver
