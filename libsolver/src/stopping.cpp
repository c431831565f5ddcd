#include "qmcrad/solver/stopping.hpp"

#include <cmath>

namespace qmcrad::solver {

double delta_e(const std::vector<double>& area, const std::vector<scene::Color>& emitted, const std::vector<scene::Color>& a,
               const std::vector<scene::Color>& b) {
  double num = 0, den = 0;
  for (std::size_t k = 0; k < area.size(); ++k) {
    num += (a[k] - b[k]).norm() * area[k];
    den += emitted[k].norm() * area[k];
  }
  return den > 0 ? num / den : 0;
}

namespace {
std::vector<scene::Color> emission_of(const scene::Scene& s) {
  std::vector<scene::Color> e(s.triangle_count());
  for (std::size_t t = 0; t < e.size(); ++t)
    e[t] = s.material_of(t).emission_map ? s.mean_emission(t, scene::Scene::kWholeTriangle) : s.material_of(t).emission;
  return e;
}
}  // namespace

double delta_e(const scene::Scene& s, const std::vector<scene::Color>& a, const std::vector<scene::Color>& b) {
  return delta_e(s.area(), emission_of(s), a, b);
}

bool DeltaEStop::add(const scene::Scene& scene, const std::vector<scene::Color>& reflected) {
  return add(scene.area(), emission_of(scene), reflected);
}

bool DeltaEStop::add(const std::vector<double>& area, const std::vector<scene::Color>& emitted,
                     const std::vector<scene::Color>& reflected) {
  if (!last_.empty()) {
    const double d = delta_e(area, emitted, last_, reflected);
    history_.push_back(d);
    below_ = d < epsilon_ ? below_ + 1 : 0;
  }
  last_ = reflected;
  return below_ >= window_;
}

std::optional<std::size_t> DeltaEStop::windows_to_stop(const std::vector<double>& history, double epsilon, std::uint32_t window) {
  std::uint32_t below = 0;
  for (std::size_t w = 0; w < history.size(); ++w) {
    below = history[w] < epsilon ? below + 1 : 0;
    // history[w] compares the estimates after windows w + 1 and w + 2.
    if (below >= window) return w + 2;
  }
  return std::nullopt;
}

}  // namespace qmcrad::solver
