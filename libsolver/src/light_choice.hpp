#pragma once
// Which emitters an eye sample's direct light evaluates, apart from how each is evaluated
// (internal). One small type per rule (RenderOptions::light_choice) behind one interface,
// chosen once per render (make_light_rule): sample() says which emitters a shading point's
// eye sample evaluates, with what weight and at which points of each, and pmf() the
// probability that it evaluates a given one. The renderer's direct() is then one code
// path: for every pick, the mean over the light samples of weight x each point's estimate
// (gather/estimator.cpp). Delta emitters (points, spots, parallel light: is_delta) bring their light
// from one direction without noise, so every rule evaluates each of them at every eye
// sample, once, up to kMaxDeltaLights of them (as pbrt and Cycles treat a few lamps);
// past that many they join the rule's choice like the others. The rules, over the rest:
//  - All: every emitter at every sample, weight 1, each emitter's points from its own
//    Owen-scrambled Sobol (0,2)-sequence over the pixel's samples;
//  - Stratified, Local: one emitter per light sample, from a uniform u: the emitter whose
//    interval of a cumulative table holds u (cumulative_table.hpp), weight 1 / its
//    probability, and u rescaled to [0, 1) inside that interval for the point on it, so that a stratified u stratifies the
//    emitter and the point together. The table is the emitters' power (Stratified), or each
//    one's exact unoccluded contribution at the shading point, mixed with the power of the
//    emitters that may contribute (Local);
//  - Permutation, the paper's rule: a per-pixel permutation pi_p; with LS <= OS emitters,
//    sample j evaluates pi_p(j mod LS), weight LS; with LS <= 4 OS, it evaluates
//    pi_p(j mod OS), pi_p(j mod OS + OS), ..., weight OS: over every OS samples of a
//    pixel, every emitter once; with more, one, chosen in proportion to its power, weight
//    1 / its probability.
// A new rule is a type here and a case in make_light_rule, not an edit of the estimator.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <numeric>
#include <vector>

#include "qmcrad/qmc/bits.hpp"
#include "qmcrad/scene/scene.hpp"
#include "qmcrad/solver/render.hpp"

#include "cumulative_table.hpp"
#include "emitters/emitters.hpp"
#include "sampling.hpp"

namespace qmcrad::solver::detail {

// A thread's working space for the rules: the pixel's permutation, a local table.
struct LightScratch {
  std::vector<std::uint32_t> perm;
  std::vector<double> cdf;
};

// Where a light choice is made: the shading point x with its (shading) normal n, eye
// sample j of pixel.
struct LightQuery {
  scene::Vec3 x, n;
  std::uint64_t pixel;
  std::uint32_t j;
  LightScratch& scratch;
};

// What a rule picks for one eye sample: emitters, each with a weight and its points (2-D
// uniforms for Emitters::incident), points [first, first + count) of points.
struct LightPicks {
  struct Pick {
    std::uint32_t emitter;
    double weight;
    std::uint32_t first, count;
  };
  std::vector<Pick> picks;
  std::vector<std::array<double, 2>> points;
  void clear() {
    picks.clear();
    points.clear();
  }
  void add(std::uint32_t emitter, double weight) {
    picks.push_back({emitter, weight, static_cast<std::uint32_t>(points.size()), 0});
  }
  void point(double u1, double u2) {
    points.push_back({u1, u2});
    ++picks.back().count;
  }
};

// Up to this many delta emitters are evaluated at every eye sample (one shadow ray each).
inline constexpr std::size_t kMaxDeltaLights = 16;

class LightRule {
 public:
  LightRule(const Emitters& emitters, const RenderOptions& o) : emitters_(emitters), o_(o) {
    const bool apart = delta_count(emitters) <= kMaxDeltaLights;
    position_.assign(emitters.size(), kAlways);
    for (std::uint32_t k = 0; k < emitters.size(); ++k) {
      if (apart && emitters.delta(k)) {
        always_.push_back(k);
      } else {
        position_[k] = static_cast<std::uint32_t>(members_.size());
        members_.push_back(k);
      }
    }
  }
  virtual ~LightRule() = default;
  LightRule(const LightRule&) = delete;
  LightRule& operator=(const LightRule&) = delete;

  virtual LightChoice choice() const = 0;
  // Before a pixel's eye samples (the permutation's set-up).
  virtual void begin_pixel(std::uint64_t /*pixel*/, LightScratch& /*scratch*/) const {}
  // The emitters eye sample q.j of q.pixel evaluates at q.x, their weights and points (o.light_samples each
  // light sample), into out (cleared first).
  virtual void sample(const LightQuery& q, LightPicks& out) const = 0;
  // The probability that one light sample at q evaluates emitter k (All, and a delta
  // emitter evaluated at every sample: 1).
  double pmf(const LightQuery& q, std::uint32_t k) const { return position_[k] == kAlways ? 1.0 : member_pmf(q, position_[k]); }

  // The emitters the rule chooses among (all but the delta ones evaluated at every sample).
  static std::size_t chosen_count(const Emitters& emitters) {
    return delta_count(emitters) <= kMaxDeltaLights ? emitters.size() - delta_count(emitters) : emitters.size();
  }

 protected:
  static constexpr std::uint32_t kAlways = 0xFFFFFFFFu;
  static std::size_t delta_count(const Emitters& emitters) {
    std::size_t n = 0;
    for (std::size_t k = 0; k < emitters.size(); ++k) n += emitters.delta(k) ? 1u : 0u;
    return n;
  }
  // Clears out and adds the delta emitters evaluated at every sample: one point each (its
  // sample does not depend on it), weighted by the light samples it stands for.
  void begin(LightPicks& out) const {
    out.clear();
    for (const std::uint32_t k : always_) {
      out.add(k, static_cast<double>(o_.light_samples));
      out.point(0.5, 0.5);
    }
  }
  // The probability that one light sample evaluates member m (members_[m]).
  virtual double member_pmf(const LightQuery& q, std::uint32_t m) const = 0;

  // The keys of a (0,2)-sequence: k0 from the given key, k1 from it another way.
  static std::array<std::uint64_t, 2> keys(std::uint64_t k0) { return {k0, qmc::mix64(k0 ^ salt::kSecondKey)}; }

  const Emitters& emitters_;
  const RenderOptions& o_;
  ScrambledSobolPairs pairs_;
  std::vector<std::uint32_t> members_, always_;  // the emitters chosen among; those evaluated every sample
  std::vector<std::uint32_t> position_;          // per emitter, its index in members_ (kAlways: none)
};

// All: every emitter, each from its own sequence over the pixel's samples (points
// j N .. j N + N - 1): stratified per emitter across the pixel.
class AllEmitters final : public LightRule {
 public:
  using LightRule::LightRule;
  LightChoice choice() const override { return LightChoice::All; }
  void sample(const LightQuery& q, LightPicks& out) const override {
    begin(out);
    for (const std::uint32_t k : members_) {
      out.add(k, 1.0);
      const auto [k0, k1] = keys(qmc::hash_words(o_.seed, q.pixel, salt::kAllEmitters + k));
      for (std::uint32_t i = 0; i < o_.light_samples; ++i) {
        const auto [u1, u2] = pairs_(std::uint64_t{q.j} * o_.light_samples + i, k0, k1);
        out.point(u1, u2);
      }
    }
  }

 private:
  double member_pmf(const LightQuery&, std::uint32_t) const override { return 1.0; }
};

// Stratified and Local: one emitter per light sample from a cumulative table (table()),
// jointly with the point on it, from point j N + i of the pixel's Owen-scrambled Sobol
// (0,2)-sequence.
class TableChoice : public LightRule {
 public:
  TableChoice(const Emitters& emitters, const RenderOptions& o) : LightRule(emitters, o) {
    double sum = 0;
    for (const std::uint32_t k : members_) {
      power_.push_back(emitters.power(k).sum());
      cdf_.push_back(sum += power_.back());
    }
  }

  void sample(const LightQuery& q, LightPicks& out) const override {
    begin(out);
    if (members_.empty()) return;
    const std::vector<double>* cdf = table(q);
    if (!cdf) return;
    const auto [k0, k1] = keys(qmc::hash_words(o_.seed, q.pixel, salt::kLightTable));
    for (std::uint32_t i = 0; i < o_.light_samples; ++i) {
      const auto [u1, u2] = pairs_(std::uint64_t{q.j} * o_.light_samples + i, k0, k1);
      const TablePick p = pick_interval(*cdf, u1);
      out.add(members_[p.index], 1 / p.probability);
      out.point(p.u, u2);
    }
  }

 protected:
  // The table at q over members_ (cumulative, last entry > 0), or null when none reaches q.x.
  virtual const std::vector<double>* table(const LightQuery& q) const = 0;
  double member_pmf(const LightQuery& q, std::uint32_t m) const override {
    const std::vector<double>* cdf = table(q);
    if (!cdf) return 0;
    return ((*cdf)[m] - (m ? (*cdf)[m - 1] : 0.0)) / cdf->back();
  }

  std::vector<double> power_;  // per member, summed over the channels
  std::vector<double> cdf_;    // cumulative power
};

class StratifiedChoice final : public TableChoice {
 public:
  using TableChoice::TableChoice;
  LightChoice choice() const override { return LightChoice::Stratified; }

 private:
  const std::vector<double>* table(const LightQuery&) const override {
    return cdf_.empty() || !(cdf_.back() > 0) ? nullptr : &cdf_;
  }
};

class LocalChoice final : public TableChoice {
 public:
  // The share of the power in a local table: bounds the estimator's weight 1 / p where the
  // contribution estimate is far too low (an emitter next to the shading point).
  static constexpr double kPowerShare = 0.1;

  using TableChoice::TableChoice;
  LightChoice choice() const override { return LightChoice::Local; }

 private:
  // Per emitter its unoccluded contribution at x (Emitters::unoccluded: exact, the mean of
  // what incident() estimates for it), normalised and mixed with the power of the emitters
  // whose lit side x is on (every emitter incident() may return light from).
  const std::vector<double>* table(const LightQuery& q) const override {
    std::vector<double>& cdf = q.scratch.cdf;
    cdf.resize(members_.size());
    double contribution = 0, power = 0;
    for (std::uint32_t k = 0; k < members_.size(); ++k) {
      cdf[k] = -1;  // x sees the emitter's unlit side (or its plane): it adds nothing
      if (!emitters_.illuminates(members_[k], q.x)) continue;
      cdf[k] = emitters_.unoccluded(members_[k], q.x, q.n);
      contribution += cdf[k];
      power += power_[k];
    }
    if (!(power > 0)) return nullptr;
    // The power share keeps every emitter that x may see choosable, also where the
    // contribution is zero by rounding (an emitter in x's tangent plane).
    const double share = contribution > 0 ? kPowerShare : 1.0;
    double sum = 0;
    for (std::uint32_t k = 0; k < members_.size(); ++k) {
      if (cdf[k] >= 0) sum += (contribution > 0 ? (1 - share) * cdf[k] / contribution : 0.0) + share * power_[k] / power;
      cdf[k] = sum;
    }
    return &cdf;
  }
};

// The paper's rule (see the file's comment). An emitter is evaluated at N points of a net
// of the sample's own.
class PermutationChoice final : public LightRule {
 public:
  // Up to this many emitters per eye sample, the permutation scheme.
  static constexpr std::uint32_t kFactor = 4;

  PermutationChoice(const Emitters& emitters, const RenderOptions& o, std::uint64_t sample_keys)
      : LightRule(emitters, o), lights_(static_cast<std::uint32_t>(members_.size())), sample_keys_(sample_keys) {
    double sum = 0;
    for (const std::uint32_t k : members_) cdf_.push_back(sum += emitters.power(k).sum());
  }
  LightChoice choice() const override { return LightChoice::Permutation; }

  // The permutation of the emitters for pixel (Fisher-Yates keyed by seed and pixel), built
  // only where the rule uses it: O(LS) per pixel is too much when every triangle emits.
  void begin_pixel(std::uint64_t pixel, LightScratch& scratch) const override {
    if (lights_ > kFactor * o_.spp) return;
    std::vector<std::uint32_t>& perm = scratch.perm;
    perm.resize(lights_);
    std::iota(perm.begin(), perm.end(), 0u);
    for (std::size_t k = perm.size(); k > 1; --k)
      std::swap(perm[k - 1], perm[qmc::mix64(qmc::hash_words(o_.seed, pixel, k)) % k]);
  }

  void sample(const LightQuery& q, LightPicks& out) const override {
    begin(out);
    if (lights_ == 0) return;
    const std::uint64_t key = qmc::hash_words(o_.seed, q.pixel * sample_keys_ + q.j, salt::kPermutation);
    const std::vector<std::uint32_t>& perm = q.scratch.perm;
    if (lights_ <= o_.spp) {
      add(out, perm[q.j % lights_], static_cast<double>(lights_), key);
    } else if (lights_ <= kFactor * o_.spp) {
      for (std::uint32_t k = q.j % o_.spp; k < lights_; k += o_.spp) add(out, perm[k], static_cast<double>(o_.spp), key + k);
    } else {
      const TablePick p = pick_interval(cdf_, static_cast<double>(qmc::mix64(key) >> 11) * 0x1p-53);
      add(out, p.index, 1 / p.probability, key + 1);
    }
  }

 private:
  double member_pmf(const LightQuery&, std::uint32_t k) const override {
    if (lights_ <= o_.spp) return 1.0 / lights_;
    if (lights_ <= kFactor * o_.spp) return 1.0 / o_.spp;
    return power_share(k);
  }
  double power_share(std::size_t k) const { return (cdf_[k] - (k ? cdf_[k - 1] : 0.0)) / cdf_.back(); }
  // Member k with weight, its N points from the light key's own net.
  void add(LightPicks& out, std::uint32_t k, double weight, std::uint64_t light_key) const {
    out.add(members_[k], weight);
    const std::uint64_t k0 = qmc::mix64(light_key), k1 = qmc::mix64(light_key ^ salt::kSecondKey);
    for (std::uint32_t i = 0; i < o_.light_samples; ++i) {
      const auto [u1, u2] = pairs_(i, k0, k1);
      out.point(u1, u2);
    }
  }

  std::uint32_t lights_;
  std::uint64_t sample_keys_;  // eye sample j of pixel p is sample p sample_keys_ + j of the image
  std::vector<double> cdf_;    // cumulative power
};

// The rule in effect for a choice and a number of emitters.
inline LightChoice effective_light_choice(LightChoice c, std::size_t lights) {
  if (c == LightChoice::Auto) c = lights <= kMaxAllLights ? LightChoice::All : LightChoice::Local;
  return c == LightChoice::Local && lights > kMaxLocalLights ? LightChoice::Stratified : c;
}

// The rule in effect for o.light_choice over the emitters it chooses among (sample_keys: the eye samples a
// pixel's keys are spaced by).
inline std::unique_ptr<LightRule> make_light_rule(const Emitters& emitters, const RenderOptions& o, std::uint64_t sample_keys) {
  switch (effective_light_choice(o.light_choice, LightRule::chosen_count(emitters))) {
    case LightChoice::All: return std::make_unique<AllEmitters>(emitters, o);
    case LightChoice::Stratified: return std::make_unique<StratifiedChoice>(emitters, o);
    case LightChoice::Local: return std::make_unique<LocalChoice>(emitters, o);
    case LightChoice::Auto:  // (never in effect)
    case LightChoice::Permutation: break;
  }
  return std::make_unique<PermutationChoice>(emitters, o, sample_keys);
}

}  // namespace qmcrad::solver::detail
