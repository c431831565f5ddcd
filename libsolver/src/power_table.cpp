#include "power_table.hpp"

#include <stdexcept>

#include "qmcrad/solver/particle.hpp"

#include "cumulative_table.hpp"

namespace qmcrad::solver::detail {

PowerTable::PowerTable(const scene::Scene& s) : PowerTable(Emitters(s)) {}

PowerTable::PowerTable(const Emitters& emitters) {
  if (emitters.empty()) throw std::invalid_argument("the scene has no light: no material emits");
  for (std::size_t k = 0; k < emitters.size(); ++k) {
    emitters_.push_back({0, 0, 0, emitters.ref(k), {}});
    total_ += emitters.power(k);
  }
  const double totals[3] = {total_.r, total_.g, total_.b};
  double sum = 0;
  for (std::size_t k = 0; k < emitters.size(); ++k) {
    const scene::Color& p = emitters.power(k);
    const double v[3] = {p.r, p.g, p.b};
    double w = 0;
    for (std::size_t c = 0; c < 3; ++c)
      if (totals[c] > 0) w += v[c] / totals[c];
    emitters_[k].weight = w;
    emitters_[k].lo = sum;
    emitters_[k].cdf = sum += w;
  }
  const std::size_t cells = emitters_.size();
  std::size_t k = 0;
  for (std::size_t j = 0; j < cells; ++j) {
    const double bound = sum * static_cast<double>(j) / static_cast<double>(cells);
    while (k < cells && emitters_[k].cdf <= bound) ++k;
    guide_.push_back({bound, static_cast<std::uint32_t>(k)});
  }
  cells_per_weight_ = sum > 0 ? static_cast<double>(cells) / sum : 0.0;  // 0: powers that underflowed, cell 0
  // The start power of a path from emitter k, channel c: (Phi_kc / S_c) (W / w_k), in
  // 2^-60 units of S_c / N (W = sum of the weights, w_k = emitter k's weight).
  for (std::size_t l = 0; l < emitters.size(); ++l) {
    const scene::Color& p = emitters.power(l);
    const double v[3] = {p.r, p.g, p.b};
    for (std::size_t c = 0; c < 3; ++c)
      if (totals[c] > 0 && emitters_[l].weight > 0)
        emitters_[l].power[c] = static_cast<std::uint64_t>(v[c] / totals[c] * (sum / emitters_[l].weight) * kPowerScale + 0.5);
  }
}

PowerTable::Start PowerTable::pick(double u) const {
  const std::size_t n = emitters_.size();
  const double x = u * emitters_.back().cdf;
  // The first emitter whose cdf exceeds x (std::upper_bound's answer), from the guide.
  std::size_t j = cell(x);
  while (j > 0 && guide_[j].bound > x) --j;           // rounding may put x below cell j
  while (j + 1 < n && guide_[j + 1].bound <= x) ++j;  // or above it
  std::size_t k = guide_[j].first;
  while (k < n && emitters_[k].cdf <= x) ++k;
  k = settle_interval(k, n, [&](std::size_t i) { return emitters_[i].cdf; });
  const Entry& e = emitters_[k];
  return {static_cast<std::uint32_t>(k), e.ref, rescaled(x, e.lo, e.weight), e.power};
}

}  // namespace qmcrad::solver::detail
