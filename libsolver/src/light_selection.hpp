#pragma once
// Which lights an eye sample's direct light evaluates, apart from how each is evaluated
// (internal). A rule calls each(light, key) for the lights it picks, in order, and returns
// the weight of their sum:
//  - every light (RenderOptions::all_lights), weight 1;
//  - the paper's per-pixel permutation pi_p: with LS <= OS lights, sample j evaluates
//    pi_p(j mod LS), weight LS; with LS <= 4 OS, it evaluates pi_p(j), pi_p(j + OS), ...,
//    weight OS: over a pixel, every light once;
//  - more lights: one, chosen in proportion to its power, weight 1 / its probability.
// A new rule is a new branch here, not an edit of the estimator.

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <vector>

#include "qmcrad/qmc/bits.hpp"
#include "qmcrad/solver/render.hpp"

namespace qmcrad::solver::detail {

class LightSelection {
 public:
  // Up to this many lights per eye sample, the permutation scheme.
  static constexpr std::uint32_t kPermutationFactor = 4;

  LightSelection(const scene::Scene& s, const RenderOptions& o) : lights_(static_cast<std::uint32_t>(s.lights.size())), o_(o) {
    double sum = 0;
    for (std::size_t k = 0; k < s.lights.size(); ++k) {
      const std::uint32_t t = s.lights[k];
      const double sides = !s.two_sided.empty() && s.two_sided[t] ? 2.0 : 1.0;
      cdf_.push_back(sum += sides * s.light_power[k].sum());
    }
  }

  /// Whether the rule needs a pixel's light permutation.
  bool uses_permutation() const { return !o_.all_lights && lights_ <= kPermutationFactor * o_.spp; }

  /// The permutation of the lights for pixel (Fisher-Yates keyed by seed and pixel).
  void permutation(std::uint64_t pixel, std::vector<std::uint32_t>& perm) const {
    perm.resize(lights_);
    std::iota(perm.begin(), perm.end(), 0u);
    for (std::size_t k = perm.size(); k > 1; --k) std::swap(perm[k - 1], perm[qmc::mix64(qmc::hash_words(o_.seed, pixel, k)) % k]);
  }

  template <class Each>
  double choose(std::uint64_t key, std::uint32_t j, const std::vector<std::uint32_t>& perm, Each&& each) const {
    if (o_.all_lights) {
      for (std::uint32_t k = 0; k < lights_; ++k) each(k, key + k);
      return 1;
    }
    if (lights_ <= o_.spp) {
      each(perm[j % lights_], key);
      return static_cast<double>(lights_);
    }
    if (lights_ <= kPermutationFactor * o_.spp) {
      for (std::uint32_t k = j; k < lights_; k += o_.spp) each(perm[k], key + k);
      return static_cast<double>(o_.spp);
    }
    const double u = static_cast<double>(qmc::mix64(key) >> 11) * 0x1p-53 * cdf_.back();
    auto k = static_cast<std::size_t>(std::upper_bound(cdf_.begin(), cdf_.end(), u) - cdf_.begin());
    k = std::min(k, cdf_.size() - 1);
    const double p = (cdf_[k] - (k ? cdf_[k - 1] : 0.0)) / cdf_.back();
    each(static_cast<std::uint32_t>(k), key + 1);
    return 1 / p;
  }

 private:
  std::uint32_t lights_;
  const RenderOptions& o_;
  std::vector<double> cdf_;  // cumulative power (both sides of two-sided lights)
};

}  // namespace qmcrad::solver::detail
