#pragma once
// The element layout's sort (internal; particle_array.cpp): a generation's keys ordered by
// a field of their bits, the bits below it already in order.

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace qmcrad::solver::detail {

// Sorts v, whose values are in increasing order of their bits below lo and have none above
// lo + width, by bits [lo, lo + width) alone, stably: the order std::sort gives them. A least
// significant digit radix sort, 11 bits a pass, a pass skipped when its digit is the same
// for every value (the exponent's bits of coordinates in [0, 1), mostly); short runs go
// to std::sort. scratch is the pass's buffer.
inline void sort_by_bits(std::span<std::uint64_t> v, unsigned lo, unsigned width, std::vector<std::uint64_t>& scratch) {
  constexpr unsigned kDigit = 11;
  constexpr std::size_t kShort = 256;  // below it the histograms cost more than a comparison sort
  if (v.size() < kShort) {
    std::sort(v.begin(), v.end());
    return;
  }
  scratch.resize(v.size());
  std::span<std::uint64_t> from = v, to(scratch.data(), v.size());
  std::array<std::size_t, std::size_t{1} << kDigit> count;
  for (unsigned shift = lo; shift < lo + width; shift += kDigit) {
    const unsigned bits = std::min(kDigit, lo + width - shift);
    const std::uint64_t mask = (std::uint64_t{1} << bits) - 1;
    count.fill(0);
    for (const std::uint64_t x : from) ++count[(x >> shift) & mask];
    if (count[(from[0] >> shift) & mask] == from.size()) continue;  // one digit: nothing moves
    std::size_t sum = 0;
    for (std::size_t d = 0; d <= mask; ++d) sum += std::exchange(count[d], sum);
    for (const std::uint64_t x : from) to[count[(x >> shift) & mask]++] = x;
    std::swap(from, to);
  }
  if (from.data() != v.data()) std::copy(from.begin(), from.end(), v.begin());
}

}  // namespace qmcrad::solver::detail
