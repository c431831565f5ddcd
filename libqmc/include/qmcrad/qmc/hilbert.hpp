#pragma once
// Position along a Hilbert curve of the unit square: the order in which array-RQMC sorts
// states of two coordinates before they take their points (Lécot; L'Ecuyer et al.), so
// that states close on the square take points close in the order.

#include <algorithm>
#include <array>
#include <cstdint>

namespace qmcrad::qmc {

/// The index of (x, y), clamped to [0, 1], along the Hilbert curve of 2^bits x 2^bits cells
/// (bits in 1 .. 31): 0 .. 4^bits - 1, neighbouring cells at consecutive indices.
constexpr std::uint64_t hilbert_index(double x, double y, unsigned bits) {
  const std::uint32_t last = (std::uint32_t{1} << bits) - 1;
  auto cell = [last](double c) { return static_cast<std::uint32_t>(std::clamp(c, 0.0, 1.0) * last); };
  const std::uint32_t px = cell(x), py = cell(y);
  // The curve's recursion as a state machine, a level at a time from the top bit: the
  // state is how the square has been turned so far (bit 0: x and y swapped, bit 1: both
  // mirrored), which gives the level's quadrant digit and the next state. A table of the
  // 4 states x 4 cells, not a branch a level on the hits' random bits (the loop's
  // mispredictions were 9% of the element layout's time).
  //   kStep[(state << 2) | (bx << 1) | by] = (next state << 2) | digit
  constexpr auto kStep = [] {
    std::array<std::uint8_t, 16> t{};
    for (unsigned state = 0; state < 4; ++state)
      for (unsigned b = 0; b < 4; ++b) {
        const unsigned bx = b >> 1, by = b & 1, swapped = state & 1, mirrored = state >> 1;
        const unsigned rx = (swapped ? by : bx) ^ mirrored, ry = (swapped ? bx : by) ^ mirrored;
        const unsigned next = ry ? state : (state ^ 1u) ^ (rx << 1);  // a swap, mirrored too when rx
        t[(state << 2) | b] = static_cast<std::uint8_t>((next << 2) | ((3 * rx) ^ ry));
      }
    return t;
  }();
  std::uint64_t d = 0;
  unsigned state = 0;
  for (unsigned level = bits; level-- > 0;) {
    const unsigned step = kStep[(state << 2) | (((px >> level) & 1u) << 1) | ((py >> level) & 1u)];
    d = (d << 2) | (step & 3u);
    state = step >> 2;
  }
  return d;
}

}  // namespace qmcrad::qmc
