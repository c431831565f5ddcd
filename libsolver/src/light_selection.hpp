#pragma once
// Which lights an eye sample's direct light evaluates, apart from how each is evaluated
// (internal). Two families:
//  - choose(), the paper's rule (LightChoice::Permutation): it calls each(light, key) for
//    the lights it picks, in order, and returns the weight of their sum:
//     - a per-pixel permutation pi_p: with LS <= OS
//       lights, sample j evaluates pi_p(j mod LS), weight LS; with LS <= 4 OS, it
//       evaluates pi_p(j mod OS), pi_p(j mod OS + OS), ..., weight OS: over every OS
//       samples of a pixel, every light once;
//     - more lights: one, chosen in proportion to its power, weight 1 / its probability;
//  - pick(): one light from a uniform u (Stratified, Local): the light whose interval of a
//    cumulative table holds u, its probability, and u rescaled to [0, 1) inside that
//    interval, so that a stratified u stratifies the light and the point on it together.
//    The table is the lights' power (Stratified), or each light's exact unoccluded
//    contribution at the shading point (local_table), mixed with the power of the lights
//    that may contribute.
// All needs no rule: the renderer evaluates every light. A new rule is a new branch here,
// not an edit of the estimator.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <vector>

#include "qmcrad/qmc/bits.hpp"
#include "qmcrad/scene/scene.hpp"
#include "qmcrad/solver/render.hpp"

namespace qmcrad::solver::detail {

class LightSelection {
 public:
  // Up to this many lights per eye sample, the permutation scheme.
  static constexpr std::uint32_t kPermutationFactor = 4;

  // Above this many lights, Local is Stratified: its table costs O(LS) per light sample.
  static constexpr std::uint32_t kMaxLocalLights = 64;
  // Auto: All up to this many lights, then Local, then Stratified.
  static constexpr std::uint32_t kMaxAllLights = 16;
  // The share of the power in a local table: bounds the estimator's weight 1 / p where the
  // contribution estimate is far too low (a light next to the shading point).
  static constexpr double kPowerShare = 0.1;

  LightSelection(const scene::Scene& s, const RenderOptions& o)
      : s_(s), lights_(static_cast<std::uint32_t>(s.lights.size())), o_(o),
        choice_(effective(o.light_choice, lights_)) {
    double sum = 0;
    for (std::size_t k = 0; k < s.lights.size(); ++k) {
      const std::uint32_t t = s.lights[k];
      const double sides = two_sided(t) ? 2.0 : 1.0;
      power_.push_back(sides * s.light_power[k].sum());
      cdf_.push_back(sum += power_.back());
      const scene::Color& e = s.material_of(t).emission;
      radiance_.push_back(e.r + e.g + e.b);
    }
  }

  /// The rule in effect for a choice and a number of lights.
  static LightChoice effective(LightChoice c, std::uint32_t lights) {
    if (c == LightChoice::Auto) c = lights <= kMaxAllLights ? LightChoice::All : LightChoice::Local;
    return c == LightChoice::Local && lights > kMaxLocalLights ? LightChoice::Stratified : c;
  }

  /// The rule in effect (Local above kMaxLocalLights lights is Stratified).
  LightChoice choice() const { return choice_; }
  bool picks() const { return choice_ == LightChoice::Local || choice_ == LightChoice::Stratified; }

  /// Whether the rule needs a pixel's light permutation.
  bool uses_permutation() const { return choice_ == LightChoice::Permutation && lights_ <= kPermutationFactor * o_.spp; }

  /// Whether x is on a lit side of light triangle t (not in its plane): where else the
  /// light adds nothing.
  bool lit_from(std::uint32_t t, scene::Vec3 x) const {
    const double facing = scene::dot(s_.normal[t], x - s_.vertex(t, 0));
    return facing > 0 || (two_sided(t) && facing < 0);
  }

  /// The power table (cumulative, both sides of two-sided lights).
  const std::vector<double>& power_table() const { return cdf_; }

  /// The local table at x (unit normal n) into cdf: per light, its unoccluded contribution
  /// at x, sum(L0) x the projected solid angle of the part of it above x's tangent plane
  /// (Lambert's polygon formula, exact: the mean of what light_point estimates for it),
  /// normalised and mixed with the power of the lights whose lit side x is on (every light
  /// light_point may return light from). All zero: no light reaches x.
  void local_table(scene::Vec3 x, scene::Vec3 n, std::vector<double>& cdf) const {
    cdf.resize(lights_);
    double contribution = 0, power = 0;
    for (std::uint32_t k = 0; k < lights_; ++k) {
      const std::uint32_t t = s_.lights[k];
      cdf[k] = -1;  // x sees the light's unlit side (or its plane): it adds nothing
      if (!lit_from(t, x)) continue;
      cdf[k] = radiance_[k] * projected_solid_angle(x, n, s_.vertex(t, 0), s_.vertex(t, 1), s_.vertex(t, 2));
      contribution += cdf[k];
      power += power_[k];
    }
    if (!(power > 0)) {
      std::fill(cdf.begin(), cdf.end(), 0.0);
      return;
    }
    // The power share keeps every light that x may see choosable, also where the
    // contribution is zero by rounding (a light in x's tangent plane).
    const double share = contribution > 0 ? kPowerShare : 1.0;
    double sum = 0;
    for (std::uint32_t k = 0; k < lights_; ++k) {
      if (cdf[k] >= 0) sum += (contribution > 0 ? (1 - share) * cdf[k] / contribution : 0.0) + share * power_[k] / power;
      cdf[k] = sum;
    }
  }

  /// The integral of cos(theta) over the directions from x (unit normal n) to the part of
  /// triangle (A, B, C) above x's tangent plane: the triangle clipped to the plane (at most
  /// a quadrilateral), then Lambert's formula, half the absolute sum over its edges of the
  /// edge's angle times n . the unit normal of the plane through x and the edge.
  static double projected_solid_angle(scene::Vec3 x, scene::Vec3 n, scene::Vec3 A, scene::Vec3 B, scene::Vec3 C) {
    const scene::Vec3 in[3] = {A - x, B - x, C - x};
    scene::Vec3 poly[4];
    int m = 0;
    for (int i = 0; i < 3; ++i) {
      const scene::Vec3 p = in[i], q = in[(i + 1) % 3];
      const double hp = scene::dot(n, p), hq = scene::dot(n, q);
      if (hp >= 0) poly[m++] = p;  // the plane's own points are kept (a wall meeting a floor)
      if ((hp > 0 && hq < 0) || (hp < 0 && hq > 0)) poly[m++] = p + (hp / (hp - hq)) * (q - p);
    }
    if (m < 3) return 0;
    double sum = 0;
    for (int i = 0; i < m; ++i) {
      const double lp = scene::length(poly[i]), lq = scene::length(poly[(i + 1) % m]);
      if (!(lp > 0) || !(lq > 0)) continue;  // a corner at x: its edges add nothing
      const scene::Vec3 a = (1 / lp) * poly[i], b = (1 / lq) * poly[(i + 1) % m];
      const scene::Vec3 c = scene::cross(a, b);
      const double lc = scene::length(c);
      if (!(lc > 0)) continue;
      sum += std::atan2(lc, scene::dot(a, b)) * scene::dot(n, c) / lc;
    }
    return 0.5 * std::abs(sum);
  }

  struct Pick {
    std::uint32_t light;
    double probability;
    double u;  // the uniform rescaled into the light's interval
  };

  /// The light of table cdf (cumulative, last entry > 0) whose interval holds u in [0, 1).
  static Pick pick(const std::vector<double>& cdf, double u) {
    const double total = cdf.back(), v = u * total;
    auto k = static_cast<std::size_t>(std::upper_bound(cdf.begin(), cdf.end(), v) - cdf.begin());
    k = std::min(k, cdf.size() - 1);
    while (k > 0 && !(cdf[k] > cdf[k - 1])) --k;  // never an empty interval (u rounding onto its end)
    const double lo = k ? cdf[k - 1] : 0.0, width = cdf[k] - lo;
    return {static_cast<std::uint32_t>(k), width / total, std::clamp((v - lo) / width, 0.0, std::nextafter(1.0, 0.0))};
  }

  /// The permutation of the lights for pixel (Fisher-Yates keyed by seed and pixel).
  void permutation(std::uint64_t pixel, std::vector<std::uint32_t>& perm) const {
    perm.resize(lights_);
    std::iota(perm.begin(), perm.end(), 0u);
    for (std::size_t k = perm.size(); k > 1; --k) std::swap(perm[k - 1], perm[qmc::mix64(qmc::hash_words(o_.seed, pixel, k)) % k]);
  }

  template <class Each>
  double choose(std::uint64_t key, std::uint32_t j, const std::vector<std::uint32_t>& perm, Each&& each) const {
    if (lights_ <= o_.spp) {
      each(perm[j % lights_], key);
      return static_cast<double>(lights_);
    }
    if (lights_ <= kPermutationFactor * o_.spp) {
      for (std::uint32_t k = j % o_.spp; k < lights_; k += o_.spp) each(perm[k], key + k);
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
  bool two_sided(std::uint32_t t) const { return !s_.two_sided.empty() && s_.two_sided[t]; }

  const scene::Scene& s_;
  std::uint32_t lights_;
  const RenderOptions& o_;
  LightChoice choice_;
  std::vector<double> power_;     // per light, both sides of two-sided lights
  std::vector<double> cdf_;       // cumulative power
  std::vector<double> radiance_;  // per light, the sum of its L0's channels
};

}  // namespace qmcrad::solver::detail
