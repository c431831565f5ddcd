#include "qmcrad/qmc/scramble.hpp"

#include "qmcrad/qmc/bits.hpp"

namespace qmcrad::qmc {

std::uint32_t permutation_element(std::uint32_t i, std::uint32_t n, std::uint32_t p) {
  std::uint32_t w = n - 1;  // mask: the smallest 2^k - 1 >= n - 1
  w |= w >> 1;
  w |= w >> 2;
  w |= w >> 4;
  w |= w >> 8;
  w |= w >> 16;
  // Each step is a bijection of the low bits selected by w; repeat until the value is in
  // range (cycle walking: fewer than 2 rounds on average, since w < 2n).
  do {
    i ^= p;
    i *= 0xe170893du;
    i ^= p >> 16;
    i ^= (i & w) >> 4;
    i ^= p >> 8;
    i *= 0x0929eb3fu;
    i ^= p >> 23;
    i ^= (i & w) >> 1;
    i *= 1u | p >> 27;
    i *= 0x6935fa69u;
    i ^= (i & w) >> 11;
    i *= 0x74dcb303u;
    i ^= (i & w) >> 2;
    i *= 0x9e501cc3u;
    i ^= (i & w) >> 2;
    i *= 0xc860a3dfu;
    i &= w;
    i ^= i >> 5;
  } while (i >= n);
  // A rotation by an offset in [0, n) (Lemire's multiply-shift instead of a division).
  const auto offset = static_cast<std::uint32_t>((std::uint64_t{p} * n) >> 32);
  i += offset;
  return i >= n ? i - n : i;
}

namespace {

std::uint32_t reverse32(std::uint32_t v) { return static_cast<std::uint32_t>(reverse_bits(v) >> 32); }

// In the reversed domain the first digit is bit 0: additions and multiplications carry
// only upwards, so bit k of the result depends on bits 0..k alone: a nested scramble.
std::uint32_t lk_hash(std::uint32_t x, std::uint32_t seed) {
  x ^= x * 0x3d20adeau;
  x += seed;
  x *= (seed >> 16) | 1u;
  x ^= x * 0x05526c56u;
  x ^= x * 0x53a22864u;
  return x;
}

}  // namespace

OwenKey::OwenKey(std::uint64_t key)
    : hi_seed(static_cast<std::uint32_t>(mix64(key))), lo_start(mix64(key + 0x9e3779b97f4a7c15ULL)) {}

std::uint64_t owen_scramble_base2(std::uint64_t v, const OwenKey& key) {
  const auto hi = static_cast<std::uint32_t>(v >> 32);
  const auto lo = static_cast<std::uint32_t>(v);
  const std::uint32_t hi_s = reverse32(lk_hash(reverse32(hi), key.hi_seed));
  // hash_words(key, hi, 0x0ee1) from its first step, which depends on the key alone.
  const std::uint64_t h = mix64(key.lo_start ^ (std::uint64_t{hi} + 0x632be59bd9b4e019ULL));
  const auto lo_key = static_cast<std::uint32_t>(mix64(h ^ (0x0ee1 + 0x85157af5ULL)));
  const std::uint32_t lo_s = reverse32(lk_hash(reverse32(lo), lo_key));
  return (std::uint64_t{hi_s} << 32) | lo_s;
}

std::uint64_t owen_scramble_base2(std::uint64_t v, std::uint64_t key) {
  const auto hi = static_cast<std::uint32_t>(v >> 32);
  const auto lo = static_cast<std::uint32_t>(v);
  const std::uint32_t hi_s = reverse32(lk_hash(reverse32(hi), static_cast<std::uint32_t>(mix64(key))));
  const std::uint32_t lo_key = static_cast<std::uint32_t>(hash_words(key, hi, 0x0ee1));
  const std::uint32_t lo_s = reverse32(lk_hash(reverse32(lo), lo_key));
  return (std::uint64_t{hi_s} << 32) | lo_s;
}

}  // namespace qmcrad::qmc
