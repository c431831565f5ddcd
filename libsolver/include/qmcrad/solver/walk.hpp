#pragma once
// The layout of one random walk of the particle pass (docs/ALGORITHM.md section 4): path i uses
// u(i, 0 .. 2M+3): two coordinates choose the start on a light, two the first direction,
// and two more each of the M further segments.

#include <cstdint>

namespace qmcrad::solver {

/// Dimensions of one walk with M bounces (M + 1 segments): 2M + 4; a discrete walk
/// (particle.hpp's Termination::Discrete) draws a new start on each element hit: 4M + 4.
inline constexpr std::uint32_t walk_dimensions(std::uint32_t bounces, bool discrete = false) {
  return discrete ? 4 * bounces + 4 : 2 * bounces + 4;
}

/// The default M: the smallest M whose relative truncation bias rho_max^(M+2) is below
/// tolerance. (The tallies hold T^0 .. T^M L0, so the radiance of reflection holds terms
/// up to T^(M+1); the first term left out is relatively rho_max^(M+2).) rho_max = 0 gives
/// M = 0. Throws std::invalid_argument for rho_max outside [0, 1) (the series does not
/// converge at 1) or a tolerance outside (0, 1), naming the value.
std::uint32_t default_bounces(double rho_max, double tolerance = 1e-3);

/// The tolerance of walks whose cost does not grow with M (roulette, hybrid, discrete):
/// their cap leaves out less than a double's rounding of the power, so they are unbiased
/// in double precision (rho = 1/2: M = 52, and 2^-53 of the paths reach it).
inline constexpr double kUnbiasedTolerance = 0x1p-53;

}  // namespace qmcrad::solver
