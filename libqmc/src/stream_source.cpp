// The pseudo-random baselines: the Park–Miller LCG and the inversive congruential
// generator as single streams laid out by point (point i, dimension j is element
// i * dims + j; the seed shifts the start), and Philox4x32-10 with counter (point,
// dimension) and the seed as its key.

#include <array>
#include <string>

#include "qmcrad/qmc/bits.hpp"
#include "qmcrad/qmc/error.hpp"
#include "qmcrad/qmc/generators.hpp"

#include "source.hpp"

namespace qmcrad::qmc::detail {

namespace {

class CongruentialSource final : public Source {
 public:
  CongruentialSource(const SequenceInfo& info, const SequenceOptions& o)
      : name_(info.name), lcg_(info.generator == Generator::Lcg), dims_(o.dims), seed_(o.seed),
        period_(lcg_ ? kLcgPeriod : kIcgPeriod) {}

  double sample(std::uint64_t i, std::uint32_t j) const override {
    const std::uint64_t n = position(i, j) + 1;
    return static_cast<double>(lcg_ ? lcg_state(n) : icg_state(n)) / static_cast<double>(kMersenne31);
  }

  void coordinates(std::uint64_t i, std::uint32_t first, std::span<double> out) const override {
    if (out.empty()) return;
    const auto count = static_cast<std::uint32_t>(out.size());
    position(i, first + count - 1);  // the last element must be inside the period
    if (lcg_) {
      // One jump to the first element, then plain steps (the stream is periodic, so
      // stepping across the seed offset's wrap is exact).
      std::uint64_t x = lcg_state(position(i, first) + 1);
      for (std::uint32_t k = 0; k < count; ++k) {
        out[k] = static_cast<double>(x) / static_cast<double>(kMersenne31);
        x = lcg_next(x);
      }
      return;
    }
    // Step the Moebius map projectively, x = X/Z -> (X + Z)/X, with no inverse per step
    // (x = 0 goes to 1, skipping infinity as the ICG does), then invert all Z at once with
    // one modular inverse (Montgomery's batch inversion).
    constexpr std::uint64_t p = kMersenne31;
    constexpr std::uint32_t kChunk = 64;  // coordinates per batch inversion (stack buffers)
    std::array<std::uint64_t, kChunk> xs{}, zs{}, prefix{};
    std::uint64_t x = icg_state(position(i, first) + 1), z = 1;
    for (std::uint32_t at = 0; at < count; at += kChunk) {
      const std::uint32_t n = std::min(kChunk, count - at);
      for (std::uint32_t k = 0; k < n; ++k) {
        xs[k] = x;
        zs[k] = z;
        prefix[k] = k == 0 ? z : prefix[k - 1] * z % p;
        if (x == 0) {
          x = 1;
          z = 1;
        } else {
          const std::uint64_t next_x = (x + z) % p;
          z = x;
          x = next_x;
        }
      }
      std::uint64_t inv = inverse_mod(prefix[n - 1], p);  // 1 / (Z_0 ... Z_(n-1))
      for (std::uint32_t k = n; k-- > 0;) {
        const std::uint64_t inv_z = k == 0 ? inv : inv * prefix[k - 1] % p;
        inv = inv * zs[k] % p;
        out[at + k] = static_cast<double>(xs[k] * inv_z % p) / static_cast<double>(p);
      }
    }
  }

 private:
  // The stream element of (i, j), shifted by the seed; a point past the period is refused.
  std::uint64_t position(std::uint64_t i, std::uint32_t j) const {
    const u128 n = static_cast<u128>(i) * dims_ + j;
    if (n >= period_)
      throw QmcError(name_ + ": point " + std::to_string(i) + " with " + std::to_string(dims_) +
                     " dimensions needs stream element " +
                     (n >> 64 ? std::string("> 2^64") : std::to_string(static_cast<std::uint64_t>(n))) +
                     ", past the generator's period " + std::to_string(period_));
    return static_cast<std::uint64_t>((n + seed_ % period_) % period_);
  }

  std::string name_;
  bool lcg_;
  std::uint32_t dims_;
  std::uint64_t seed_, period_;
};

class PhiloxSource final : public Source {
 public:
  explicit PhiloxSource(const SequenceOptions& o)
      : key_{static_cast<std::uint32_t>(o.seed), static_cast<std::uint32_t>(o.seed >> 32)} {}

  double sample(std::uint64_t i, std::uint32_t j) const override {
    const auto w = block(i, j);
    const unsigned h = (j & 1) * 2;
    return fixed_to_double((std::uint64_t{w[h]} << 32) | w[h + 1]);
  }

  // Philox gives dimensions 2k and 2k+1 from one counter.
  void coordinates(std::uint64_t i, std::uint32_t first, std::span<double> out) const override {
    const auto end = first + static_cast<std::uint32_t>(out.size());
    for (std::uint32_t j = first; j < end;) {
      const auto w = block(i, j);
      if ((j & 1) == 0) out[j++ - first] = fixed_to_double((std::uint64_t{w[0]} << 32) | w[1]);
      if (j < end) out[j++ - first] = fixed_to_double((std::uint64_t{w[2]} << 32) | w[3]);
    }
  }

 private:
  std::array<std::uint32_t, 4> block(std::uint64_t i, std::uint32_t j) const {
    return philox4x32_10({j >> 1, 0, static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(i >> 32)}, key_);
  }

  std::array<std::uint32_t, 2> key_;
};

}  // namespace

std::unique_ptr<Source> make_stream_source(const SequenceInfo& info, const SequenceOptions& options) {
  if (info.generator == Generator::Philox) return std::make_unique<PhiloxSource>(options);
  return std::make_unique<CongruentialSource>(info, options);
}

}  // namespace qmcrad::qmc::detail
