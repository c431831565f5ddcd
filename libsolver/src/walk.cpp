#include "qmcrad/solver/walk.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace qmcrad::solver {

std::uint32_t default_bounces(double rho_max, double tolerance) {
  if (!(rho_max >= 0.0 && rho_max < 1.0))
    throw std::invalid_argument("maximum reflectance " + std::to_string(rho_max) +
                                " is outside [0, 1): the Neumann series does not converge");
  if (!(tolerance > 0.0 && tolerance < 1.0))
    throw std::invalid_argument("truncation tolerance " + std::to_string(tolerance) + " is outside (0, 1)");
  if (rho_max == 0.0) return 0;
  // rho^(M+2) < tol  <=>  M > log(tol)/log(rho) - 2. Start from the closed form and step,
  // so that rounding in the logarithms cannot give an M one off.
  const double estimate = std::floor(std::log(tolerance) / std::log(rho_max)) - 2.0;
  auto m = static_cast<std::uint32_t>(std::max(0.0, std::min(estimate, 4e9)));
  auto bias = [&](std::uint32_t k) { return std::pow(rho_max, static_cast<double>(k) + 2.0); };
  while (m > 0 && bias(m - 1) < tolerance) --m;
  while (bias(m) >= tolerance) ++m;
  return m;
}

}  // namespace qmcrad::solver
