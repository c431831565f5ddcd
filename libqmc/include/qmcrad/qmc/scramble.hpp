#pragma once
// Randomisations as small pure functions of (digit or bits, key). A key is derived per
// (seed, dimension) by the sequences, so a coordinate never depends on how many
// dimensions are in use.

#include <cstdint>

namespace qmcrad::qmc {

/// Element i of a pseudo-random permutation of {0, ..., n-1} chosen by key (Kensler 2013,
/// "Correlated multi-jittered sampling": a hash that is a bijection on the next power of
/// two, cycle-walked into range). n <= 2^31.
std::uint32_t permutation_element(std::uint32_t i, std::uint32_t n, std::uint32_t key);

/// Nested uniform (Owen) scrambling in base 2 of a 64-bit binary fraction v (its most
/// significant bit is the first digit): every digit is flipped by a function of the key and
/// of all more significant digits only, so aligned elementary intervals map onto each other
/// and nets stay nets. The first 32 digits use the hash of Burley (2020, "Practical
/// hash-based Owen scrambling") in its improved form (Vegdahl 2021) on the reversed bits;
/// the last 32 use the same hash keyed by the key and the whole 32-digit prefix.
std::uint64_t owen_scramble_base2(std::uint64_t v, std::uint64_t key);

/// A key of owen_scramble_base2 with the work that depends on the key alone done once: a
/// sequence scrambling many points of one dimension keeps one per dimension.
struct OwenKey {
  explicit OwenKey(std::uint64_t key);
  std::uint32_t hi_seed;   ///< the first 32 digits' hash seed
  std::uint64_t lo_start;  ///< the first step of the last 32 digits' key hash
};
/// owen_scramble_base2(v, key) for the OwenKey of key: the same bits, at less cost.
std::uint64_t owen_scramble_base2(std::uint64_t v, const OwenKey& key);

}  // namespace qmcrad::qmc
