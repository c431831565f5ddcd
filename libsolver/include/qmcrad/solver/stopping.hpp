#pragma once
// When the particle pass stops: the paper's adaptive termination (docs/ALGORITHM.md
// section 4), here DeltaEStop (the word "adaptive" is left to the element mesh). Every
// delta-N paths the estimate is compared with the previous one,
//   dE(N1, N2) = sum_k d(L_Ak(N1), L_Ak(N2)) |A_k| / sum_k |L0_k| |A_k|,
// d the Euclidean distance of the RGB vectors, and the pass stops when T windows in a row
// have dE < epsilon. Needs an extensible sequence.

#include <cstdint>
#include <optional>
#include <vector>

#include "qmcrad/scene/scene.hpp"

namespace qmcrad::solver {

/// dE between two estimates of the reflected radiance (per triangle) of scene. 0 when the
/// scene emits nothing.
double delta_e(const scene::Scene& scene, const std::vector<scene::Color>& a, const std::vector<scene::Color>& b);
/// The same over any elements, given their areas and emitted radiance.
double delta_e(const std::vector<double>& area, const std::vector<scene::Color>& emitted, const std::vector<scene::Color>& a,
               const std::vector<scene::Color>& b);

/// The stopping rule's state: feed it the estimate after every window.
class DeltaEStop {
 public:
  DeltaEStop(double epsilon, std::uint32_t window) : epsilon_(epsilon), window_(window) {}
  /// Adds the estimate at the end of a window; true when the rule says stop.
  bool add(const scene::Scene& scene, const std::vector<scene::Color>& reflected);
  /// The same over elements (a solution's area, emitted and reflected).
  bool add(const std::vector<double>& area, const std::vector<scene::Color>& emitted, const std::vector<scene::Color>& reflected);
  /// dE of each window after the first.
  const std::vector<double>& history() const { return history_; }

  /// The number of windows after which the rule stops for epsilon, given a dE history
  /// (history[w] compares windows w and w+1); nothing if it never does. Lets one run
  /// answer for several epsilons.
  static std::optional<std::size_t> windows_to_stop(const std::vector<double>& history, double epsilon, std::uint32_t window);

 private:
  double epsilon_;
  std::uint32_t window_;
  std::uint32_t below_ = 0;
  std::vector<scene::Color> last_;
  std::vector<double> history_;
};

}  // namespace qmcrad::solver
