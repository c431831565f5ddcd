// The base-2 family: Sobol's sequence (Joe–Kuo directions, natural order), unrandomised,
// with nested uniform (Owen) scrambling (a base-2 hash), or with a random digital shift.

#include <algorithm>
#include <array>
#include <bit>
#include <vector>

#include "qmcrad/qmc/bits.hpp"
#include "qmcrad/qmc/scramble.hpp"

#include "source.hpp"

namespace qmcrad::qmc::detail {

namespace {

class SobolSource final : public Source {
 public:
  SobolSource(const SequenceInfo& info, const SequenceOptions& o, std::uint32_t native)
      : randomisation_(info.randomisation), native_(native) {
    columns_.reserve(std::size_t{native} * 64);
    for (std::uint32_t j = 0; j < native; ++j) {
      const auto c = sobol_columns(j);
      columns_.insert(columns_.end(), c.begin(), c.end());
    }
    rows_.resize(columns_.size());
    for (std::uint32_t j = 0; j < native; ++j)
      for (unsigned k = 0; k < 64; ++k) rows_[std::size_t{k} * native + j] = columns_[std::size_t{j} * 64 + k];
    if (randomisation_ != Randomisation::None)
      for (std::uint32_t j = 0; j < native; ++j) keys_.push_back(hash_words(o.seed, j, kSaltDimension));
    if (randomisation_ == Randomisation::Owen)
      for (const std::uint64_t k : keys_) owen_keys_.emplace_back(k);
    // steps_[t][j]: the XOR of dimension j's columns 0 .. t.
    steps_.resize(rows_.size());
    for (unsigned t = 0; t < 64; ++t)
      for (std::uint32_t j = 0; j < native; ++j)
        steps_[std::size_t{t} * native + j] =
            rows_[std::size_t{t} * native + j] ^ (t > 0 ? steps_[std::size_t{t - 1} * native + j] : 0);
  }

  bool steps() const override { return true; }
  void raw_bits(std::uint64_t i, std::span<std::uint64_t> bits) const override {
    std::fill(bits.begin(), bits.end(), 0);
    for (std::uint64_t rest = i; rest != 0; rest &= rest - 1) {
      const std::uint64_t* row = rows_.data() + std::size_t(std::countr_zero(rest)) * native_;
      for (std::size_t k = 0; k < bits.size(); ++k) bits[k] ^= row[k];
    }
  }
  const std::uint64_t* step_row(unsigned t) const override { return steps_.data() + std::size_t{t} * native_; }
  void finish(const std::uint64_t* bits, std::uint32_t first, std::span<double> out) const override {
    for (std::size_t k = 0; k < out.size(); ++k)
      out[k] = fixed_to_double(randomise(bits[k], first + static_cast<std::uint32_t>(k)));
  }

  double sample(std::uint64_t i, std::uint32_t j) const override { return fixed_to_double(*binary_value(i, j)); }

  std::optional<std::uint64_t> binary_value(std::uint64_t i, std::uint32_t j) const override {
    return randomise(xor_columns(columns_.data() + std::size_t{j} * 64, i), j);
  }

  // Walks the index's bits once and XORs whole rows (contiguous, vectorisable), in chunks of
  // stack-sized buffers.
  void coordinates(std::uint64_t i, std::uint32_t first, std::span<double> out) const override {
    constexpr std::uint32_t kChunk = 256;
    std::array<std::uint64_t, kChunk> bits{};
    const auto end = first + static_cast<std::uint32_t>(out.size());
    for (std::uint32_t at = first; at < end; at += kChunk) {
      const std::uint32_t n = std::min(kChunk, end - at);
      std::fill_n(bits.begin(), n, 0);
      for (std::uint64_t rest = i; rest != 0; rest &= rest - 1) {
        const std::uint64_t* row = rows_.data() + std::size_t(std::countr_zero(rest)) * native_ + at;
        for (std::uint32_t k = 0; k < n; ++k) bits[k] ^= row[k];
      }
      for (std::uint32_t k = 0; k < n; ++k) out[at - first + k] = fixed_to_double(randomise(bits[k], at + k));
    }
  }

  std::optional<std::uint32_t> base(std::uint32_t) const override { return 2; }

 private:
  std::uint64_t randomise(std::uint64_t v, std::uint32_t j) const {
    switch (randomisation_) {
      case Randomisation::Owen: return owen_scramble_base2(v, owen_keys_[j]);
      case Randomisation::DigitalShift: return v ^ keys_[j];
      default: return v;
    }
  }

  Randomisation randomisation_;
  std::uint32_t native_;
  std::vector<std::uint64_t> columns_;  // 64 columns per dimension
  std::vector<std::uint64_t> rows_;     // the same, bit-major: [bit][dimension]
  std::vector<std::uint64_t> keys_;     // randomised: one key per dimension
  std::vector<OwenKey> owen_keys_;      // Owen: the same keys, their per-key hashing done
  std::vector<std::uint64_t> steps_;    // [trailing ones][dimension]: see Source::step_row
};

}  // namespace

std::unique_ptr<Source> make_sobol_source(const SequenceInfo& info, const SequenceOptions& options, std::uint32_t native_dims) {
  return std::make_unique<SobolSource>(info, options, native_dims);
}

}  // namespace qmcrad::qmc::detail
