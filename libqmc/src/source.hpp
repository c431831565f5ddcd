#pragma once
// The parts a Sequence is made of (internal). A source is one generator with its
// randomiser, serving the native dimensions of a catalogue entry: a family of radical
// inverses in base b (Halton, Hammersley, Faure: no randomiser, digit permutations, Owen
// scrambling), the base-2 Sobol family (none, Owen, digital shift), and the pseudo-random
// streams (lcg and icg with a stream offset, Philox with a counter key). The Sequence adds
// the range checks and the padding past the native dimensions.
//
// A new sequence is a catalogue entry (sequence.cpp) naming its generator and randomiser,
// and, for a new generator, a source here; a new scramble of a family is a Randomisation
// value and its branch in that family's file.

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>

#include "qmcrad/qmc/sequence.hpp"

namespace qmcrad::qmc::detail {

class Source {
 public:
  virtual ~Source() = default;
  /// u(i, j) for a native dimension j.
  virtual double sample(std::uint64_t i, std::uint32_t j) const = 0;
  /// Native coordinates first .. first + out.size() - 1; equal to sample().
  virtual void coordinates(std::uint64_t i, std::uint32_t first, std::span<double> out) const {
    for (std::size_t k = 0; k < out.size(); ++k) out[k] = sample(i, first + static_cast<std::uint32_t>(k));
  }
  /// Coordinates computed in base 2: the 64-bit binary fraction, or nothing.
  virtual std::optional<std::uint64_t> binary_value(std::uint64_t, std::uint32_t) const { return std::nullopt; }
  /// The b-adic output digits (most significant first) of a digit-based coordinate: the
  /// count written (the rest of out is zero), or nothing when j is not digit-based.
  virtual std::optional<unsigned> digits(std::uint64_t, std::uint32_t, std::span<std::uint32_t>) const { return std::nullopt; }
  /// The digit base of coordinate j, or nothing.
  virtual std::optional<std::uint32_t> base(std::uint32_t) const { return std::nullopt; }

  // Stepping (SequenceCursor): a base-2 digital sequence in natural order takes point i's
  // unrandomised bits to point i + 1's by one XOR per dimension, with the XOR of generator
  // columns 0 .. t, t the number of trailing ones of i (i ^ (i + 1) = 2^(t+1) - 1).
  /// Whether this source steps (then the three below are defined).
  virtual bool steps() const { return false; }
  /// The unrandomised bits of native coordinates 0 .. bits.size() - 1 of point i.
  virtual void raw_bits(std::uint64_t, std::span<std::uint64_t>) const {}
  /// The XOR taking a point whose index has t trailing ones to the next: one word per
  /// native dimension, native_dims words.
  virtual const std::uint64_t* step_row(unsigned) const { return nullptr; }
  /// Coordinates first .. first + out.size() - 1 from their unrandomised bits (bits[0] is
  /// coordinate first's): randomised and converted, equal to sample().
  virtual void finish(const std::uint64_t*, std::uint32_t, std::span<double>) const {}
};

/// The source of a catalogue entry for these options, serving native_dims dimensions.
std::unique_ptr<Source> make_radical_inverse_source(const SequenceInfo& info, const SequenceOptions& options,
                                                    std::uint32_t native_dims);
std::unique_ptr<Source> make_sobol_source(const SequenceInfo& info, const SequenceOptions& options, std::uint32_t native_dims);
std::unique_ptr<Source> make_stream_source(const SequenceInfo& info, const SequenceOptions& options);

// Salts keep the randomisations of different purposes independent for one seed.
inline constexpr std::uint64_t kSaltDimension = 0x51d1;
inline constexpr std::uint64_t kSaltPadShuffle = 0x5af1e;
inline constexpr std::uint64_t kSaltPadScramble = 0x5c4a;

/// XOR of the generator-matrix columns selected by the bits of i.
inline std::uint64_t xor_columns(const std::uint64_t* columns, std::uint64_t i) {
  std::uint64_t x = 0;
  while (i != 0) {
    x ^= columns[std::countr_zero(i)];
    i &= i - 1;
  }
  return x;
}

}  // namespace qmcrad::qmc::detail
