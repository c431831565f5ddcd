#include "qmcrad/qmc/sequence.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <limits>
#include <string>

#include <boost/random/detail/sobol_table.hpp>

#include "qmcrad/qmc/bits.hpp"
#include "qmcrad/qmc/error.hpp"
#include "qmcrad/qmc/scramble.hpp"

#include "source.hpp"

namespace qmcrad::qmc {

namespace {

constexpr std::uint32_t kUnlimited = std::numeric_limits<std::uint32_t>::max();
constexpr std::uint32_t kFaureMaxDims = 100000;
static_assert(kSobolMaxDims == boost::random::detail::qrng_tables::sobol::max_dimension);

// The one catalogue: every sequence, its generator and its randomiser. A new sequence is a
// line here (and, for a new generator, a source: source.hpp).
using G = Generator;
using R = Randomisation;
constexpr std::array<SequenceInfo, 13> kCatalogue{{
    {SequenceKind::Halton, "halton", "Halton: radical inverses in the first primes", false, true, kMaxPrimes, G::Halton, R::None},
    {SequenceKind::HaltonPerm, "halton-perm", "Halton, random digit permutation per (dimension, digit)", true, true, kMaxPrimes,
     G::Halton, R::DigitPermutation},
    {SequenceKind::HaltonOwen, "halton-owen", "Halton, nested uniform (Owen) scrambling by hashing", true, true, kMaxPrimes,
     G::Halton, R::Owen},
    {SequenceKind::Hammersley, "hammersley", "Hammersley point set (i/N, Halton): needs N, not extensible", false, false,
     kMaxPrimes + 1, G::Hammersley, R::None},
    {SequenceKind::Faure, "faure", "Faure: base = smallest prime >= dims, Pascal generator matrices", false, true, kFaureMaxDims,
     G::Faure, R::None},
    {SequenceKind::FaurePerm, "faure-perm", "Faure, random permutation per (dimension, output digit)", true, true, kFaureMaxDims,
     G::Faure, R::DigitPermutation},
    {SequenceKind::FaureOwen, "faure-owen", "Faure, nested uniform (Owen) scrambling by hashing", true, true, kFaureMaxDims,
     G::Faure, R::Owen},
    {SequenceKind::Sobol, "sobol", "Sobol, Joe-Kuo directions, natural order", false, true, kSobolMaxDims, G::Sobol, R::None},
    {SequenceKind::SobolOwen, "sobol-owen", "Sobol, nested uniform (Owen) scrambling, base-2 hash", true, true, kSobolMaxDims,
     G::Sobol, R::Owen},
    {SequenceKind::SobolShift, "sobol-shift", "Sobol, random digital shift per dimension", true, true, kSobolMaxDims, G::Sobol,
     R::DigitalShift},
    {SequenceKind::Lcg, "lcg", "Park-Miller linear congruential stream (16807, 2^31-1)", false, true, kUnlimited, G::Lcg,
     R::StreamOffset},
    {SequenceKind::Icg, "icg", "inversive congruential stream (p = 2^31-1, a = b = 1)", false, true, kUnlimited, G::Icg,
     R::StreamOffset},
    {SequenceKind::Random, "random", "Philox4x32-10 counter-based pseudo-random (independent)", true, true, kUnlimited, G::Philox,
     R::CounterKey},
}};

std::string catalogue_names() {
  std::string names;
  for (const auto& s : kCatalogue) names += (names.empty() ? "" : ", ") + std::string(s.name);
  return names;
}

const std::array<std::vector<std::uint64_t>, 2>& sobol_pair_columns() {
  static const std::array<std::vector<std::uint64_t>, 2> columns{sobol_columns(0), sobol_columns(1)};
  return columns;
}

std::unique_ptr<detail::Source> make_source(const SequenceInfo& info, const SequenceOptions& o, std::uint32_t native) {
  switch (info.generator) {
    case Generator::Halton:
    case Generator::Hammersley:
    case Generator::Faure: return detail::make_radical_inverse_source(info, o, native);
    case Generator::Sobol: return detail::make_sobol_source(info, o, native);
    case Generator::Lcg:
    case Generator::Icg:
    case Generator::Philox: return detail::make_stream_source(info, o);
  }
  throw QmcError("unknown generator");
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
  return info.randomised || info.randomisation == Randomisation::StreamOffset ||
         (o.padding != Padding::None && o.dims > native_dimensions(o));
}

std::uint32_t native_dimensions(const SequenceOptions& o) {
  const std::uint32_t limit = sequence_info(o.kind).max_dims;
  return std::min(o.dims, o.native_limit ? std::min(o.native_limit, limit) : limit);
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
  native_dims_ = native_dimensions(options);
  if (options.dims > native_dims_ && options.padding == Padding::None)
    throw QmcError(std::string(si.name) + ": " + std::to_string(options.dims) + " dimensions requested, at most " +
                   std::to_string(native_dims_) + " are " + (native_dims_ < si.max_dims ? "native here" : "supported") +
                   " (use padding 'scrambled-sobol' for more)");
  if (si.generator == Generator::Hammersley && options.points == 0)
    throw QmcError("hammersley: the number of points N must be given (it is a point set, not a sequence)");
  source_ = make_source(si, options, native_dims_);
}

std::uint32_t Sequence::base(std::uint32_t j) const {
  if (j >= native_dims_) return 2;
  if (const auto b = source_->base(j)) return *b;
  throw QmcError(std::string(info().name) + ": coordinate " + std::to_string(j) + " has no digit base");
}

std::uint64_t Sequence::padded_bits(std::uint64_t i, std::uint32_t j) const {
  const std::uint32_t offset = j - native_dims_;
  const std::uint64_t pair = offset / 2;
  const std::uint32_t coordinate = offset & 1;
  const std::uint64_t shuffled = owen_scramble_base2(i, hash_words(options_.seed, pair, detail::kSaltPadShuffle));
  const std::uint64_t bits = detail::xor_columns(sobol_pair_columns()[coordinate].data(), shuffled);
  return owen_scramble_base2(bits, hash_words(options_.seed, offset, detail::kSaltPadScramble));
}

void Sequence::check_dimension(std::uint32_t j) const {
  if (j >= options_.dims)
    throw QmcError(std::string(info().name) + ": dimension " + std::to_string(j) + " is past the " +
                   std::to_string(options_.dims) + " configured");
}

double Sequence::sample(std::uint64_t i, std::uint32_t j) const {
  check_dimension(j);
  return j < native_dims_ ? source_->sample(i, j) : fixed_to_double(padded_bits(i, j));
}

float Sequence::sample_float(std::uint64_t i, std::uint32_t j) const { return double_to_float(sample(i, j)); }

void Sequence::point(std::uint64_t i, std::span<double> out) const { coordinates(i, 0, out); }

void Sequence::coordinates(std::uint64_t i, std::uint32_t first, std::span<double> out) const {
  if (first > options_.dims || out.size() > options_.dims - first)
    throw QmcError(std::string(info().name) + ": coordinates " + std::to_string(first) + " .. " +
                   std::to_string(first + out.size()) + " requested, " + std::to_string(options_.dims) + " configured");
  if (out.empty()) return;
  const auto end = first + static_cast<std::uint32_t>(out.size());
  const std::uint32_t native_end = std::min(end, native_dims_);
  if (first < native_end) source_->coordinates(i, first, out.first(native_end - first));
  for (std::uint32_t j = std::max(first, native_dims_); j < end; ++j) out[j - first] = fixed_to_double(padded_bits(i, j));
}

void Sequence::digits(std::uint64_t i, std::uint32_t j, std::span<std::uint32_t> out) const {
  check_dimension(j);
  const std::optional<std::uint64_t> bits = j < native_dims_ ? source_->binary_value(i, j) : padded_bits(i, j);
  if (bits) {
    for (std::size_t k = 0; k < out.size(); ++k) out[k] = k < 64 ? static_cast<std::uint32_t>((*bits >> (63 - k)) & 1) : 0;
    return;
  }
  if (!source_->digits(i, j, out))
    throw QmcError(std::string(info().name) + ": coordinate " + std::to_string(j) + " is not digit-based");
}

}  // namespace qmcrad::qmc

namespace qmcrad::qmc {

SequenceCursor::SequenceCursor(const Sequence& sequence, std::uint32_t stepped) : sequence_(sequence) {
  if (sequence.source_->steps()) {
    stepping_ = sequence.source_.get();
    bits_.resize(std::min(sequence.native_dims(), stepped));
  }
}

void SequenceCursor::seek(std::uint64_t i) {
  if (stepping_ && valid_ && index_ != std::numeric_limits<std::uint64_t>::max() && i == index_ + 1) {
    const std::uint64_t* row = stepping_->step_row(static_cast<unsigned>(std::countr_one(index_)));
    for (std::size_t k = 0; k < bits_.size(); ++k) bits_[k] ^= row[k];
  } else if (stepping_ && (!valid_ || i != index_)) {
    stepping_->raw_bits(i, bits_);
  }
  index_ = i;
  valid_ = true;
}

void SequenceCursor::coordinates(std::uint32_t first, std::span<double> out) const {
  if (!valid_) throw QmcError("a sequence cursor read before it was placed at a point");
  if (!stepping_) return sequence_.coordinates(index_, first, out);
  const std::uint32_t dims = sequence_.dims();
  if (first > dims || out.size() > dims - first)
    throw QmcError(std::string(sequence_.info().name) + ": coordinates " + std::to_string(first) + " .. " +
                   std::to_string(first + out.size()) + " requested, " + std::to_string(dims) + " configured");
  const auto end = first + static_cast<std::uint32_t>(out.size());
  const auto stepped = static_cast<std::uint32_t>(bits_.size());
  if (first < stepped) stepping_->finish(bits_.data() + first, first, out.first(std::min(end, stepped) - first));
  if (end > stepped) {  // past the stepped dimensions: from the point
    const std::uint32_t from = std::max(first, stepped);
    sequence_.coordinates(index_, from, out.subspan(from - first));
  }
}

}  // namespace qmcrad::qmc
