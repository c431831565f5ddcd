#pragma once
// Position along a Hilbert curve of the unit square: the order in which array-RQMC sorts
// states of two coordinates before they take their points (Lécot; L'Ecuyer et al.), so
// that states close on the square take points close in the order.

#include <algorithm>
#include <cstdint>
#include <utility>

namespace qmcrad::qmc {

/// The index of (x, y), clamped to [0, 1], along the Hilbert curve of 2^bits x 2^bits cells
/// (bits in 1 .. 31): 0 .. 4^bits - 1, neighbouring cells at consecutive indices.
constexpr std::uint64_t hilbert_index(double x, double y, unsigned bits) {
  const std::uint32_t last = (std::uint32_t{1} << bits) - 1;
  auto cell = [last](double c) { return static_cast<std::uint32_t>(std::clamp(c, 0.0, 1.0) * last); };
  std::uint32_t px = cell(x), py = cell(y);
  std::uint64_t d = 0;
  for (std::uint32_t s = std::uint32_t{1} << (bits - 1); s > 0; s >>= 1) {
    const std::uint32_t rx = (px & s) ? 1u : 0u, ry = (py & s) ? 1u : 0u;
    d += std::uint64_t{s} * s * ((3 * rx) ^ ry);
    if (ry == 0) {
      if (rx == 1) {
        px = last - px;
        py = last - py;
      }
      std::swap(px, py);
    }
  }
  return d;
}

}  // namespace qmcrad::qmc
