// The base-b family: Halton (radical inverses in the first primes), Hammersley (i/N, then
// Halton) and Faure (one prime base, generator matrices the powers of Pascal's matrix),
// each unrandomised, with a random digit permutation per (dimension, digit position), or
// with nested uniform (Owen) scrambling by hashing.

#include <algorithm>
#include <array>
#include <bit>
#include <vector>

#include "qmcrad/qmc/bits.hpp"
#include "qmcrad/qmc/error.hpp"
#include "qmcrad/qmc/radical_inverse.hpp"
#include "qmcrad/qmc/scramble.hpp"

#include "source.hpp"

namespace qmcrad::qmc::detail {

namespace {

// Enough room for the digits of any base: K + 1 <= 65.
constexpr std::size_t kDigitCapacity = 66;

// The key of digit position k of a dimension whose key is key (per-digit permutations).
std::uint32_t digit_key(std::uint64_t key, unsigned k) {
  return static_cast<std::uint32_t>(mix64(key ^ ((k + 1) * 0x9e3779b97f4a7c15ULL)));
}

class RadicalInverseSource final : public Source {
 public:
  RadicalInverseSource(const SequenceInfo& info, const SequenceOptions& o, std::uint32_t native)
      : generator_(info.generator), randomisation_(info.randomisation), points_(o.points), native_(native) {
    if (generator_ == Generator::Faure) {
      build_faure();
    } else {
      const std::uint32_t radical_dims = generator_ == Generator::Hammersley ? native - 1 : native;
      for (std::uint32_t p : first_primes(radical_dims)) radix_.emplace_back(p);
    }
    if (randomisation_ != Randomisation::None)
      for (std::uint32_t j = 0; j < native; ++j) keys_.push_back(hash_words(o.seed, j, kSaltDimension));
    if (randomisation_ == Randomisation::DigitPermutation) {
      // Past an index's own digits every input digit is 0, and a per-digit permutation maps
      // it to a constant: tabulate those once per dimension.
      for (const Radix& r : radix_) zeros_stride_ = std::max(zeros_stride_, r.precision_digits);
      zeros_.assign(std::size_t{native} * zeros_stride_, 0);
      for (std::uint32_t j = 0; j < native; ++j) {
        const Radix& r = radix_of(j);
        for (unsigned k = 0; k < r.precision_digits; ++k)
          zeros_[std::size_t{j} * zeros_stride_ + k] = permutation_element(0, r.base, digit_key(keys_[j], k));
      }
    }
  }

  double sample(std::uint64_t i, std::uint32_t j) const override {
    if (const auto v = binary_value(i, j)) return fixed_to_double(*v);
    if (generator_ == Generator::Hammersley) {
      check_index(i);
      if (j == 0) return std::min(static_cast<double>(i) / static_cast<double>(points_), kOneMinusEpsilon);
      return radical_inverse(radix_[j - 1], i);
    }
    if (generator_ == Generator::Halton && randomisation_ == Randomisation::None) return radical_inverse(radix_[j], i);
    std::array<std::uint32_t, kDigitCapacity> y{};
    const unsigned n = output_digits(i, j, y);
    return fold_digits(radix_of(j), std::span(y.data(), n));
  }

  std::optional<std::uint64_t> binary_value(std::uint64_t i, std::uint32_t j) const override {
    // Halton's base-2 dimension: a permutation of {0, 1} per digit is a flip or not (an XOR
    // mask), and Owen scrambling in base 2 is the base-2 hash.
    if (generator_ != Generator::Halton || j != 0) return std::nullopt;
    if (randomisation_ == Randomisation::DigitPermutation) return reverse_bits(i) ^ keys_[0];
    if (randomisation_ == Randomisation::Owen) return owen_scramble_base2(reverse_bits(i), keys_[0]);
    return std::nullopt;
  }

  std::optional<unsigned> digits(std::uint64_t i, std::uint32_t j, std::span<std::uint32_t> out) const override {
    if (generator_ == Generator::Hammersley) {
      if (j == 0) return std::nullopt;
      check_index(i);
    }
    std::array<std::uint32_t, kDigitCapacity> y{};
    const unsigned n = output_digits(i, j, y);
    for (std::size_t k = 0; k < out.size(); ++k) out[k] = k < n ? y[k] : 0;
    return n;
  }

  std::optional<std::uint32_t> base(std::uint32_t j) const override {
    if (generator_ == Generator::Hammersley && j == 0) return std::nullopt;
    return radix_of(j).base;
  }

 private:
  const Radix& radix_of(std::uint32_t j) const {
    if (generator_ == Generator::Faure) return radix_[0];
    return radix_[generator_ == Generator::Hammersley ? j - 1 : j];
  }

  void check_index(std::uint64_t i) const {
    if (i >= points_)
      throw QmcError("hammersley: point " + std::to_string(i) + " is past the set of N = " + std::to_string(points_));
  }

  // Dimension j uses the j-th power of the Pascal matrix: entry (row, col) is
  // binom(col, row) * j^(col - row) mod b for col >= row.
  void build_faure() {
    const Radix& r = radix_.emplace_back(next_prime(std::max<std::uint32_t>(native_, 2)));
    const unsigned n = r.max_digits + 1;
    const std::uint64_t b = r.base;
    std::vector<std::uint64_t> binom(std::size_t{n} * n, 0);
    for (unsigned c = 0; c < n; ++c) {
      binom[c * n + 0] = 1;
      for (unsigned row = 1; row <= c; ++row)
        binom[c * n + row] = (binom[(c - 1) * n + row - 1] + (row <= c - 1 ? binom[(c - 1) * n + row] : 0)) % b;
    }
    faure_.assign(std::size_t{native_} * n * n, 0);
    for (std::uint32_t j = 0; j < native_; ++j) {
      std::uint32_t* mat = faure_.data() + std::size_t{j} * n * n;
      for (unsigned row = 0; row < n; ++row) {
        std::uint64_t power = 1;  // j^(col - row), and 0^0 = 1
        for (unsigned col = row; col < n; ++col) {
          mat[row * n + col] = static_cast<std::uint32_t>(binom[col * n + row] * power % b);
          power = power * j % b;
        }
      }
    }
  }

  // The output digits of coordinate j of point i: the index's digits, through Faure's
  // matrix, then randomised. Returns their count.
  unsigned output_digits(std::uint64_t i, std::uint32_t j, std::span<std::uint32_t> y) const {
    const Radix& r = radix_of(j);
    unsigned n = index_digits(r, i, y);
    if (generator_ == Generator::Faure) {
      // y_row = sum_{col >= row} C[row][col] a_col mod b: products < b^2 < 2^41 and at most
      // 65 of them, so the sum fits in 64 bits before the one reduction.
      const unsigned size = r.max_digits + 1;
      const std::uint32_t* mat = faure_.data() + std::size_t{j} * size * size;
      std::array<std::uint32_t, kDigitCapacity> a{};
      std::copy_n(y.begin(), n, a.begin());
      for (unsigned row = 0; row < n; ++row) {
        std::uint64_t sum = 0;
        for (unsigned col = row; col < n; ++col) sum += std::uint64_t{mat[row * size + col]} * a[col];
        y[row] = static_cast<std::uint32_t>(sum - r.div.quotient(sum) * r.base);
      }
    }
    if (randomisation_ == Randomisation::None) return n;
    // Scrambles set every digit down to the resolution 2^-53 (P digits), the zeros past the
    // index's own digits included, or a scrambled point would end in an unscrambled tail.
    const unsigned total = std::max(n, r.precision_digits);
    const std::uint64_t key = keys_[j];
    if (randomisation_ == Randomisation::DigitPermutation) {
      for (unsigned k = 0; k < n; ++k) y[k] = permutation_element(y[k], r.base, digit_key(key, k));
      const std::uint32_t* zeros = zeros_.data() + std::size_t{j} * zeros_stride_;
      for (unsigned k = n; k < total; ++k) y[k] = zeros[k];
    } else {
      // Nested: the permutation of digit k is keyed by the digits before it (a hash chain).
      std::uint64_t node = key;
      for (unsigned k = 0; k < total; ++k) {
        const std::uint32_t digit = k < n ? y[k] : 0;
        y[k] = permutation_element(digit, r.base, static_cast<std::uint32_t>(node));
        node = mix64(node ^ ((digit + 1) * 0x9e3779b97f4a7c15ULL));
      }
    }
    return total;
  }

  Generator generator_;
  Randomisation randomisation_;
  std::uint64_t points_;
  std::uint32_t native_;
  std::vector<Radix> radix_;          // Halton, Hammersley: one per dimension; Faure: one
  std::vector<std::uint32_t> faure_;  // (K+1)^2 Pascal-power entries per dimension
  std::vector<std::uint64_t> keys_;   // randomised: one key per dimension
  std::vector<std::uint32_t> zeros_;  // permutations: the image of digit 0, P per dimension
  unsigned zeros_stride_ = 0;
};

}  // namespace

std::unique_ptr<Source> make_radical_inverse_source(const SequenceInfo& info, const SequenceOptions& options,
                                                    std::uint32_t native_dims) {
  return std::make_unique<RadicalInverseSource>(info, options, native_dims);
}

}  // namespace qmcrad::qmc::detail
