#pragma once
// u(i, j): the j-th coordinate of point i of a low-discrepancy or pseudo-random sequence,
// in [0, 1) (never 1.0, in double or float). Stateless random access: a Sequence is
// immutable after construction, so any index range may be split across threads or
// processes and gives the same values.
//
// Usage:
//   qmc::Sequence seq({.kind = qmc::SequenceKind::SobolOwen, .dims = 64, .seed = 7});
//   double u = seq.sample(i, j);
//   seq.point(i, coords);           // coords.size() <= seq.dims()
//
// All low-discrepancy sequences run in natural (not Gray-code) order, so each aligned
// block of b^m consecutive points, [t b^m, (t+1) b^m), is a net.

#include <cstdint>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "qmcrad/qmc/radical_inverse.hpp"

namespace qmcrad::qmc {

namespace detail {
class Source;
}

enum class SequenceKind {
  Halton,      ///< (Phi_2(i), Phi_3(i), Phi_5(i), ...)
  HaltonPerm,  ///< Halton with a random digit permutation per (dimension, digit)
  HaltonOwen,  ///< Halton with nested uniform (Owen) scrambling by hashing
  Hammersley,  ///< (i/N, Phi_2(i), Phi_3(i), ...) for a given N; not extensible
  Faure,       ///< base b = smallest prime >= dims, generator matrices P^j (Pascal)
  FaurePerm,   ///< Faure with a random permutation per (dimension, output digit)
  FaureOwen,   ///< Faure with nested uniform (Owen) scrambling
  Sobol,       ///< Joe–Kuo (new-joe-kuo-6.21201) directions, 3667 dimensions
  SobolOwen,   ///< Sobol with nested uniform (Owen) scrambling, base 2 hash
  SobolShift,  ///< Sobol with a random digital shift (XOR) per dimension
  Lcg,         ///< Park–Miller LCG stream, point i = elements i*dims .. i*dims + dims-1
  Icg,         ///< inversive congruential stream, laid out like Lcg
  Random,      ///< Philox4x32-10, counter = (point, dimension): independent samples
};

/// What happens to dimensions past a sequence's own limit.
enum class Padding {
  None,            ///< asking for more dimensions is an error
  ScrambledSobol,  ///< dimensions past the limit come in pairs, each pair the first two
                   ///< Sobol dimensions (a (0,2)-sequence) Owen-scrambled and with the
                   ///< point index shuffled by a nested base-2 permutation, both keyed by
                   ///< (seed, pair): "padded replications" (Kollig & Keller 2002). Each
                   ///< pair stays a (0,m,2)-net over aligned blocks of 2^m points.
};

struct SequenceOptions {
  SequenceKind kind = SequenceKind::Sobol;
  std::uint32_t dims = 2;
  std::uint64_t seed = 0;    ///< randomised kinds: the randomisation; lcg/icg: stream offset
  std::uint64_t points = 0;  ///< Hammersley: N, the size of the point set (required)
  Padding padding = Padding::None;
  /// At most this many dimensions from the kind itself (0: its max_dims), the rest from
  /// the padding, which must then be set: an unrandomised kind's points beyond a walk's
  /// first bounces (solver::walk_sequence_options) get no values shared by every dimension.
  std::uint32_t native_limit = 0;
};

/// What makes a sequence's points, and how its seed changes them: a catalogue entry is one
/// of each (a generator of digits or binary fractions, a randomiser), as in pbrt.
enum class Generator {
  Halton,      ///< radical inverses in the first primes
  Hammersley,  ///< i/N, then Halton
  Faure,       ///< one prime base, Pascal-power generator matrices
  Sobol,       ///< base 2, Joe–Kuo directions
  Lcg,         ///< Park–Miller stream
  Icg,         ///< inversive congruential stream
  Philox,      ///< counter-based pseudo-random
};
enum class Randomisation {
  None,
  DigitPermutation,  ///< a random permutation per (dimension, digit position)
  Owen,              ///< nested uniform scrambling by hashing
  DigitalShift,      ///< a random XOR per dimension (base 2)
  StreamOffset,      ///< lcg/icg: the seed shifts the start of the stream
  CounterKey,        ///< Philox: the seed is the key
};

struct SequenceInfo {
  SequenceKind kind;
  std::string_view name;  ///< the command-line name, e.g. "sobol-owen"
  std::string_view description;
  bool randomised;         ///< the seed changes the points
  bool extensible;         ///< more points never change earlier ones
  std::uint32_t max_dims;  ///< native dimension limit (before padding)
  Generator generator;
  Randomisation randomisation;
};

/// Whether the seed changes any point of the sequence these options make: a randomised
/// kind, the stream offset of lcg/icg, or the scrambled-Sobol padding past the native
/// dimensions (keyed by the seed). Plain Halton, Faure, Sobol and Hammersley within their
/// native dimensions ignore it.
bool seed_changes_points(const SequenceOptions& options);
/// The dimensions the kind itself makes: dims, at most max_dims and the native_limit.
std::uint32_t native_dimensions(const SequenceOptions& options);

/// Every sequence, in a fixed order.
std::span<const SequenceInfo> sequence_catalogue();
const SequenceInfo& sequence_info(SequenceKind kind);
/// Parses a name from the catalogue; throws QmcError listing the names otherwise.
SequenceKind parse_sequence(std::string_view name);
Padding parse_padding(std::string_view name);

class Sequence {
 public:
  explicit Sequence(const SequenceOptions& options);

  const SequenceOptions& options() const { return options_; }
  const SequenceInfo& info() const { return sequence_info(options_.kind); }
  std::uint32_t dims() const { return options_.dims; }
  /// Dimensions served by the sequence itself; those at or past it are padded.
  std::uint32_t native_dims() const { return native_dims_; }

  /// u(i, j) in [0, 1). Throws QmcError for j >= dims(), a Hammersley i >= N, or an lcg/icg
  /// position past the generator's period.
  double sample(std::uint64_t i, std::uint32_t j) const;
  /// The same coordinate as a float (rounded down, never 1.0f).
  float sample_float(std::uint64_t i, std::uint32_t j) const;
  /// Coordinates 0 .. out.size()-1 of point i; out.size() <= dims(). Equal to sample().
  void point(std::uint64_t i, std::span<double> out) const;
  /// Coordinates first .. first + out.size() - 1 of point i (a walk that ends early needs
  /// only its first ones). Equal to sample().
  void coordinates(std::uint64_t i, std::uint32_t first, std::span<double> out) const;

  /// The b-adic digits y_0, y_1, ... (y_0 most significant) of coordinate j of point i, for
  /// the base-b kinds (Halton, Hammersley j >= 1, Faure, and their scrambles): exact
  /// integers, for net and stratification checks. Writes out.size() digits.
  void digits(std::uint64_t i, std::uint32_t j, std::span<std::uint32_t> out) const;
  /// The base of coordinate j for the digit-based kinds (2 for the Sobol kinds).
  std::uint32_t base(std::uint32_t j) const;

 private:
  friend class SequenceCursor;
  std::uint64_t padded_bits(std::uint64_t i, std::uint32_t j) const;
  void check_dimension(std::uint32_t j) const;

  SequenceOptions options_;
  std::uint32_t native_dims_ = 0;
  std::shared_ptr<const detail::Source> source_;  // the generator and its randomiser (immutable, shared by copies)
};

/// A position in a sequence for a caller that visits points mostly in index order (a
/// thread tracing a block of consecutive paths): coordinates equal Sequence::coordinates,
/// at less cost. For the Sobol kinds, moving to the next index updates the unrandomised
/// bits of every native dimension with one XOR each (natural order: the columns 0 .. t,
/// t the trailing ones of the index), and a coordinate is randomised and converted only
/// when asked; any other move, or another kind, computes the point afresh. Not thread-safe:
/// one cursor per thread, over a sequence that outlives it.
class SequenceCursor {
 public:
  /// Steps the first `stepped` dimensions (all by default): a caller that mostly reads the
  /// first few pays for those only; later ones are computed from the point, as
  /// Sequence::coordinates does, with the same values.
  explicit SequenceCursor(const Sequence& sequence, std::uint32_t stepped = std::numeric_limits<std::uint32_t>::max());
  /// Moves to point i.
  void seek(std::uint64_t i);
  std::uint64_t index() const { return index_; }
  /// Coordinates first .. first + out.size() - 1 of the current point (as Sequence::coordinates).
  void coordinates(std::uint32_t first, std::span<double> out) const;

 private:
  const Sequence& sequence_;
  const detail::Source* stepping_ = nullptr;  // the source, when it steps
  std::uint64_t index_ = 0;
  bool valid_ = false;
  std::vector<std::uint64_t> bits_;  // stepping: the unrandomised bits of the native dimensions
};

/// The 64 generator-matrix columns of Sobol dimension j (j < 3667): column k is the 64-bit
/// binary fraction contributed by bit k of the index (Joe–Kuo directions from Boost.Random).
std::vector<std::uint64_t> sobol_columns(std::uint32_t j);
inline constexpr std::uint32_t kSobolMaxDims = 3667;

}  // namespace qmcrad::qmc
