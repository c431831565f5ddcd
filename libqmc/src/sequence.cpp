#include "qmcrad/qmc/sequence.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <limits>
#include <string>

#include <boost/random/detail/sobol_table.hpp>

#include "qmcrad/qmc/error.hpp"
#include "qmcrad/qmc/generators.hpp"
#include "qmcrad/qmc/scramble.hpp"

namespace qmcrad::qmc {

namespace {

constexpr std::uint32_t kUnlimited = std::numeric_limits<std::uint32_t>::max();
constexpr std::uint32_t kFaureMaxDims = 100000;
static_assert(kSobolMaxDims == boost::random::detail::qrng_tables::sobol::max_dimension);

constexpr std::array<SequenceInfo, 13> kCatalogue{{
    {SequenceKind::Halton, "halton", "Halton: radical inverses in the first primes", false, true, kMaxPrimes},
    {SequenceKind::HaltonPerm, "halton-perm", "Halton, random digit permutation per (dimension, digit)", true, true,
     kMaxPrimes},
    {SequenceKind::HaltonOwen, "halton-owen", "Halton, nested uniform (Owen) scrambling by hashing", true, true,
     kMaxPrimes},
    {SequenceKind::Hammersley, "hammersley", "Hammersley point set (i/N, Halton): needs N, not extensible", false,
     false, kMaxPrimes + 1},
    {SequenceKind::Faure, "faure", "Faure: base = smallest prime >= dims, Pascal generator matrices", false, true,
     kFaureMaxDims},
    {SequenceKind::FaurePerm, "faure-perm", "Faure, random permutation per (dimension, output digit)", true, true,
     kFaureMaxDims},
    {SequenceKind::FaureOwen, "faure-owen", "Faure, nested uniform (Owen) scrambling by hashing", true, true,
     kFaureMaxDims},
    {SequenceKind::Sobol, "sobol", "Sobol, Joe-Kuo directions, natural order", false, true, kSobolMaxDims},
    {SequenceKind::SobolOwen, "sobol-owen", "Sobol, nested uniform (Owen) scrambling, base-2 hash", true, true,
     kSobolMaxDims},
    {SequenceKind::SobolShift, "sobol-shift", "Sobol, random digital shift per dimension", true, true,
     kSobolMaxDims},
    {SequenceKind::Lcg, "lcg", "Park-Miller linear congruential stream (16807, 2^31-1)", false, true, kUnlimited},
    {SequenceKind::Icg, "icg", "inversive congruential stream (p = 2^31-1, a = b = 1)", false, true, kUnlimited},
    {SequenceKind::Random, "random", "Philox4x32-10 counter-based pseudo-random (independent)", true, true,
     kUnlimited},
}};

std::string catalogue_names() {
  std::string names;
  for (const auto& s : kCatalogue) names += (names.empty() ? "" : ", ") + std::string(s.name);
  return names;
}

bool is_halton(SequenceKind k) {
  return k == SequenceKind::Halton || k == SequenceKind::HaltonPerm || k == SequenceKind::HaltonOwen;
}
bool is_faure(SequenceKind k) {
  return k == SequenceKind::Faure || k == SequenceKind::FaurePerm || k == SequenceKind::FaureOwen;
}
bool is_sobol(SequenceKind k) {
  return k == SequenceKind::Sobol || k == SequenceKind::SobolOwen || k == SequenceKind::SobolShift;
}
bool is_perm(SequenceKind k) { return k == SequenceKind::HaltonPerm || k == SequenceKind::FaurePerm; }
bool is_owen(SequenceKind k) { return k == SequenceKind::HaltonOwen || k == SequenceKind::FaureOwen; }

// Salts keep the randomisations of different purposes independent for one seed.
constexpr std::uint64_t kSaltDimension = 0x51d1;
constexpr std::uint64_t kSaltPadShuffle = 0x5af1e;
constexpr std::uint64_t kSaltPadScramble = 0x5c4a;

// Enough room for the digits of any base: K + 1 <= 65.
constexpr std::size_t kDigitCapacity = 66;

const std::array<std::vector<std::uint64_t>, 2>& sobol_pair_columns() {
  static const std::array<std::vector<std::uint64_t>, 2> columns{sobol_columns(0), sobol_columns(1)};
  return columns;
}

std::uint64_t xor_columns(const std::uint64_t* columns, std::uint64_t i) {
  std::uint64_t x = 0;
  while (i != 0) {
    x ^= columns[std::countr_zero(i)];
    i &= i - 1;
  }
  return x;
}

// The key of digit position k of a dimension whose key is key (per-digit permutations).
std::uint32_t digit_key(std::uint64_t key, unsigned k) {
  return static_cast<std::uint32_t>(mix64(key ^ ((k + 1) * 0x9e3779b97f4a7c15ULL)));
}

}  // namespace

std::span<const SequenceInfo> sequence_catalogue() { return kCatalogue; }

const SequenceInfo& sequence_info(SequenceKind kind) {
  for (const auto& s : kCatalogue)
    if (s.kind == kind) return s;
  throw QmcError("unknown sequence kind");
}

bool seed_changes_points(const SequenceOptions& o) {
  const SequenceInfo& info = sequence_info(o.kind);
  return info.randomised || o.kind == SequenceKind::Lcg || o.kind == SequenceKind::Icg ||
         (o.padding != Padding::None && o.dims > info.max_dims);
}

SequenceKind parse_sequence(std::string_view name) {
  for (const auto& s : kCatalogue)
    if (s.name == name) return s.kind;
  throw QmcError("unknown sequence '" + std::string(name) + "' (known: " + catalogue_names() + ")");
}

Padding parse_padding(std::string_view name) {
  if (name == "none") return Padding::None;
  if (name == "scrambled-sobol") return Padding::ScrambledSobol;
  throw QmcError("unknown padding '" + std::string(name) + "' (known: none, scrambled-sobol)");
}

std::vector<std::uint64_t> sobol_columns(std::uint32_t j) {
  using Table = boost::random::detail::qrng_tables::sobol;
  if (j >= kSobolMaxDims)
    throw QmcError("sobol: dimension " + std::to_string(j) + " is past the " + std::to_string(kSobolMaxDims) +
                   " of the Joe-Kuo table");
  // m_k: odd integers below 2^(k+1); column k is the fraction m_k / 2^(k+1).
  std::array<std::uint64_t, 64> m{};
  if (j == 0) {
    m.fill(1);  // the van der Corput sequence: the identity matrix
  } else {
    const std::uint64_t poly = Table::polynomial(j - 1);
    const unsigned degree = static_cast<unsigned>(std::bit_width(poly)) - 1;
    for (unsigned k = 0; k < degree; ++k) m[k] = Table::minit(j - 1, k);
    // Bratley & Fox's recurrence: m_k = m_{k-d} xor sum_l c_l 2^(d-l) m_{k-d+l}, where c_l
    // is bit l of the polynomial (bit 0 always set).
    for (unsigned k = degree; k < 64; ++k) {
      std::uint64_t v = m[k - degree];
      for (unsigned l = 0; l < degree; ++l)
        if ((poly >> l) & 1) v ^= m[k - degree + l] << (degree - l);
      m[k] = v;
    }
  }
  std::vector<std::uint64_t> columns(64);
  for (unsigned k = 0; k < 64; ++k) columns[k] = m[k] << (63 - k);
  return columns;
}

Sequence::Sequence(const SequenceOptions& options) : options_(options) {
  const SequenceInfo& si = sequence_info(options.kind);
  if (options.dims == 0) throw QmcError(std::string(si.name) + ": dims must be at least 1");
  if (options.dims > si.max_dims && options.padding == Padding::None)
    throw QmcError(std::string(si.name) + ": " + std::to_string(options.dims) + " dimensions requested, at most " +
                   std::to_string(si.max_dims) + " are supported (use padding 'scrambled-sobol' for more)");
  native_dims_ = std::min(options.dims, si.max_dims);

  const SequenceKind kind = options.kind;
  if (kind == SequenceKind::Hammersley && options.points == 0)
    throw QmcError("hammersley: the number of points N must be given (it is a point set, not a sequence)");
  if (is_halton(kind) || kind == SequenceKind::Hammersley) {
    const std::uint32_t radical_dims = kind == SequenceKind::Hammersley ? native_dims_ - 1 : native_dims_;
    for (std::uint32_t p : first_primes(radical_dims)) radix_.emplace_back(p);
  } else if (is_faure(kind)) {
    const Radix& r = radix_.emplace_back(next_prime(std::max<std::uint32_t>(native_dims_, 2)));
    // Dimension j uses the j-th power of the Pascal matrix: entry (row, col) is
    // binom(col, row) * j^(col - row) mod b for col >= row.
    const unsigned n = r.max_digits + 1;
    const std::uint64_t b = r.base;
    std::vector<std::uint64_t> binom(std::size_t{n} * n, 0);
    for (unsigned c = 0; c < n; ++c) {
      binom[c * n + 0] = 1;
      for (unsigned row = 1; row <= c; ++row)
        binom[c * n + row] = (binom[(c - 1) * n + row - 1] + (row <= c - 1 ? binom[(c - 1) * n + row] : 0)) % b;
    }
    faure_.assign(std::size_t{native_dims_} * n * n, 0);
    for (std::uint32_t j = 0; j < native_dims_; ++j) {
      std::uint32_t* mat = faure_.data() + std::size_t{j} * n * n;
      for (unsigned row = 0; row < n; ++row) {
        std::uint64_t power = 1;  // j^(col - row), and 0^0 = 1
        for (unsigned col = row; col < n; ++col) {
          mat[row * n + col] = static_cast<std::uint32_t>(binom[col * n + row] * power % b);
          power = power * j % b;
        }
      }
    }
  } else if (is_sobol(kind)) {
    sobol_.reserve(std::size_t{native_dims_} * 64);
    for (std::uint32_t j = 0; j < native_dims_; ++j) {
      const auto columns = sobol_columns(j);
      sobol_.insert(sobol_.end(), columns.begin(), columns.end());
    }
    sobol_rows_.resize(sobol_.size());
    for (std::uint32_t j = 0; j < native_dims_; ++j)
      for (unsigned k = 0; k < 64; ++k) sobol_rows_[std::size_t{k} * native_dims_ + j] = sobol_[std::size_t{j} * 64 + k];
  }
  if (si.randomised)
    for (std::uint32_t j = 0; j < native_dims_; ++j) keys_.push_back(hash_words(options.seed, j, kSaltDimension));
  if (is_perm(kind)) {
    // Past an index's own digits every input digit is 0, and a per-digit permutation maps
    // it to a constant: tabulate those once per dimension.
    for (const Radix& r : radix_) zeros_stride_ = std::max(zeros_stride_, r.precision_digits);
    zeros_.assign(std::size_t{native_dims_} * zeros_stride_, 0);
    for (std::uint32_t j = 0; j < native_dims_; ++j) {
      const Radix& r = is_faure(kind) ? radix_[0] : radix_[j];
      for (unsigned k = 0; k < r.precision_digits; ++k)
        zeros_[std::size_t{j} * zeros_stride_ + k] = permutation_element(0, r.base, digit_key(keys_[j], k));
    }
  }
}

std::uint64_t Sequence::dim_key(std::uint32_t j) const { return keys_[j]; }

std::uint32_t Sequence::base(std::uint32_t j) const {
  const SequenceKind k = options_.kind;
  if (j >= native_dims_) return 2;
  if (is_halton(k)) return radix_[j].base;
  if (k == SequenceKind::Hammersley && j > 0) return radix_[j - 1].base;
  if (is_faure(k)) return radix_[0].base;
  if (is_sobol(k)) return 2;
  throw QmcError(std::string(info().name) + ": coordinate " + std::to_string(j) + " has no digit base");
}

std::uint64_t Sequence::sobol_bits(std::uint64_t i, std::uint32_t j) const {
  return xor_columns(sobol_.data() + std::size_t{j} * 64, i);
}

unsigned Sequence::output_digits(std::uint64_t i, std::uint32_t j, std::span<std::uint32_t> y) const {
  const SequenceKind kind = options_.kind;
  const bool faure = is_faure(kind);
  const Radix& r = faure ? radix_[0] : radix_[kind == SequenceKind::Hammersley ? j - 1 : j];
  unsigned n = index_digits(r, i, y);
  if (faure) {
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
  if (!is_perm(kind) && !is_owen(kind)) return n;
  // Scrambles set every digit down to the resolution 2^-53 (P digits), the zeros past the
  // index's own digits included, or a scrambled point would end in an unscrambled tail.
  const unsigned total = std::max(n, r.precision_digits);
  const std::uint64_t key = dim_key(j);
  if (is_perm(kind)) {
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

bool Sequence::binary_value(std::uint64_t i, std::uint32_t j, std::uint64_t& v) const {
  if (j >= native_dims_) {
    v = padded_bits(i, j);
    return true;
  }
  switch (options_.kind) {
    case SequenceKind::Sobol:
      v = sobol_bits(i, j);
      return true;
    case SequenceKind::SobolOwen:
      v = owen_scramble_base2(sobol_bits(i, j), dim_key(j));
      return true;
    case SequenceKind::SobolShift:
      v = sobol_bits(i, j) ^ dim_key(j);
      return true;
    case SequenceKind::HaltonPerm:
      if (j != 0) return false;
      // Base 2: a permutation of {0, 1} per digit is a flip or not: an XOR mask.
      v = reverse_bits(i) ^ dim_key(0);
      return true;
    case SequenceKind::HaltonOwen:
      if (j != 0) return false;
      v = owen_scramble_base2(reverse_bits(i), dim_key(0));
      return true;
    default:
      return false;
  }
}

double Sequence::sample_native(std::uint64_t i, std::uint32_t j) const {
  if (std::uint64_t v; binary_value(i, j, v)) return fixed_to_double(v);
  switch (options_.kind) {
    case SequenceKind::Halton:
      return radical_inverse(radix_[j], i);
    case SequenceKind::Hammersley:
      check_hammersley_index(i);
      if (j == 0) return std::min(static_cast<double>(i) / static_cast<double>(options_.points), kOneMinusEpsilon);
      return radical_inverse(radix_[j - 1], i);
    case SequenceKind::Lcg:
      return static_cast<double>(lcg_state(stream_position(i, j, kLcgPeriod) + 1)) / static_cast<double>(kMersenne31);
    case SequenceKind::Icg:
      return static_cast<double>(icg_state(stream_position(i, j, kIcgPeriod) + 1)) / static_cast<double>(kMersenne31);
    case SequenceKind::Random: {
      const auto w = philox4x32_10(
          {j >> 1, 0, static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(i >> 32)},
          {static_cast<std::uint32_t>(options_.seed), static_cast<std::uint32_t>(options_.seed >> 32)});
      const unsigned h = (j & 1) * 2;
      return fixed_to_double((std::uint64_t{w[h]} << 32) | w[h + 1]);
    }
    default:  // the digit-scrambled Halton kinds and the Faure kinds
      break;
  }
  std::array<std::uint32_t, kDigitCapacity> y{};
  const unsigned n = output_digits(i, j, y);
  return fold_digits(is_faure(options_.kind) ? radix_[0] : radix_[j], std::span(y.data(), n));
}

std::uint64_t Sequence::padded_bits(std::uint64_t i, std::uint32_t j) const {
  const std::uint32_t offset = j - native_dims_;
  const std::uint64_t pair = offset / 2;
  const std::uint32_t coordinate = offset & 1;
  const std::uint64_t shuffled = owen_scramble_base2(i, hash_words(options_.seed, pair, kSaltPadShuffle));
  const std::uint64_t bits = xor_columns(sobol_pair_columns()[coordinate].data(), shuffled);
  return owen_scramble_base2(bits, hash_words(options_.seed, offset, kSaltPadScramble));
}

std::uint64_t Sequence::stream_position(std::uint64_t i, std::uint32_t j, std::uint64_t period) const {
  const u128 n = static_cast<u128>(i) * options_.dims + j;
  if (n >= period)
    throw QmcError(std::string(info().name) + ": point " + std::to_string(i) + " with " +
                   std::to_string(options_.dims) + " dimensions needs stream element " +
                   (n >> 64 ? std::string("> 2^64") : std::to_string(static_cast<std::uint64_t>(n))) +
                   ", past the generator's period " + std::to_string(period));
  return static_cast<std::uint64_t>((n + options_.seed % period) % period);
}

void Sequence::check_dimension(std::uint32_t j) const {
  if (j >= options_.dims)
    throw QmcError(std::string(info().name) + ": dimension " + std::to_string(j) + " is past the " +
                   std::to_string(options_.dims) + " configured");
}

void Sequence::check_hammersley_index(std::uint64_t i) const {
  if (i >= options_.points)
    throw QmcError("hammersley: point " + std::to_string(i) + " is past the set of N = " +
                   std::to_string(options_.points));
}

double Sequence::sample(std::uint64_t i, std::uint32_t j) const {
  check_dimension(j);
  return j < native_dims_ ? sample_native(i, j) : fixed_to_double(padded_bits(i, j));
}

float Sequence::sample_float(std::uint64_t i, std::uint32_t j) const { return double_to_float(sample(i, j)); }

void Sequence::point(std::uint64_t i, std::span<double> out) const { coordinates(i, 0, out); }

void Sequence::coordinates(std::uint64_t i, std::uint32_t first, std::span<double> out) const {
  if (first > options_.dims || out.size() > options_.dims - first)
    throw QmcError(std::string(info().name) + ": coordinates " + std::to_string(first) + " .. " +
                   std::to_string(first + out.size()) + " requested, " + std::to_string(options_.dims) + " configured");
  if (out.empty()) return;
  const auto count = static_cast<std::uint32_t>(out.size());
  const std::uint32_t end = first + count;
  switch (options_.kind) {
    case SequenceKind::Lcg: {
      // One jump to the first element, then plain steps (the stream is periodic, so
      // stepping across the seed offset's wrap is exact).
      stream_position(i, end - 1, kLcgPeriod);  // the last element must be inside the period
      std::uint64_t x = lcg_state(stream_position(i, first, kLcgPeriod) + 1);
      for (std::uint32_t k = 0; k < count; ++k) {
        out[k] = static_cast<double>(x) / static_cast<double>(kMersenne31);
        x = lcg_next(x);
      }
      return;
    }
    case SequenceKind::Icg: {
      // Step the Moebius map projectively, x = X/Z -> (X + Z)/X, with no inverse per step
      // (x = 0 goes to 1, skipping infinity as the ICG does), then invert all Z at once with
      // one modular inverse (Montgomery's batch inversion).
      stream_position(i, end - 1, kIcgPeriod);
      constexpr std::uint64_t p = kMersenne31;
      constexpr std::uint32_t kChunk = 64;  // coordinates per batch inversion (stack buffers)
      std::array<std::uint64_t, kChunk> xs{}, zs{}, prefix{};
      std::uint64_t x = icg_state(stream_position(i, first, kIcgPeriod) + 1), z = 1;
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
      return;
    }
    case SequenceKind::Random: {
      // Philox gives dimensions 2k and 2k+1 from one counter.
      const std::array<std::uint32_t, 2> key{static_cast<std::uint32_t>(options_.seed),
                                             static_cast<std::uint32_t>(options_.seed >> 32)};
      for (std::uint32_t j = first; j < end;) {
        const auto w = philox4x32_10({j >> 1, 0, static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(i >> 32)}, key);
        if ((j & 1) == 0) out[j++ - first] = fixed_to_double((std::uint64_t{w[0]} << 32) | w[1]);
        if (j < end) out[j++ - first] = fixed_to_double((std::uint64_t{w[2]} << 32) | w[3]);
      }
      return;
    }
    case SequenceKind::Sobol:
    case SequenceKind::SobolOwen:
    case SequenceKind::SobolShift: {
      // Walk the index's bits once and XOR whole rows (contiguous, vectorisable), in chunks
      // of stack-sized buffers.
      constexpr std::uint32_t kChunk = 256;
      std::array<std::uint64_t, kChunk> bits{};
      const std::uint32_t native_end = std::min(end, native_dims_);
      for (std::uint32_t at = first; at < native_end; at += kChunk) {
        const std::uint32_t n = std::min(kChunk, native_end - at);
        std::fill_n(bits.begin(), n, 0);
        for (std::uint64_t rest = i; rest != 0; rest &= rest - 1) {
          const std::uint64_t* row = sobol_rows_.data() + std::size_t(std::countr_zero(rest)) * native_dims_ + at;
          for (std::uint32_t k = 0; k < n; ++k) bits[k] ^= row[k];
        }
        for (std::uint32_t k = 0; k < n; ++k) {
          std::uint64_t v = bits[k];
          if (options_.kind == SequenceKind::SobolOwen) v = owen_scramble_base2(v, keys_[at + k]);
          if (options_.kind == SequenceKind::SobolShift) v ^= keys_[at + k];
          out[at - first + k] = fixed_to_double(v);
        }
      }
      for (std::uint32_t j = std::max(first, native_dims_); j < end; ++j) out[j - first] = fixed_to_double(padded_bits(i, j));
      return;
    }
    default:
      for (std::uint32_t j = first; j < end; ++j)
        out[j - first] = j < native_dims_ ? sample_native(i, j) : fixed_to_double(padded_bits(i, j));
  }
}

void Sequence::digits(std::uint64_t i, std::uint32_t j, std::span<std::uint32_t> out) const {
  const SequenceKind kind = options_.kind;
  check_dimension(j);
  if (std::uint64_t bits; binary_value(i, j, bits)) {
    for (std::size_t k = 0; k < out.size(); ++k) out[k] = k < 64 ? static_cast<std::uint32_t>((bits >> (63 - k)) & 1) : 0;
    return;
  }
  if (!(is_halton(kind) || is_faure(kind) || (kind == SequenceKind::Hammersley && j > 0)))
    throw QmcError(std::string(info().name) + ": coordinate " + std::to_string(j) + " is not digit-based");
  if (kind == SequenceKind::Hammersley) check_hammersley_index(i);
  std::array<std::uint32_t, kDigitCapacity> y{};
  const unsigned n = output_digits(i, j, y);
  for (std::size_t k = 0; k < out.size(); ++k) out[k] = k < n ? y[k] : 0;
}

}  // namespace qmcrad::qmc
