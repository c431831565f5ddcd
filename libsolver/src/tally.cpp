#include "qmcrad/solver/tally.hpp"

#include "qmcrad/qmc/bits.hpp"

namespace qmcrad::solver {

// The 128-bit integer's own conversion, correctly rounded (GCC's and Clang's), kept out of
// the public header: the bits every tally has always converted to.
double Tally::to_double() const { return static_cast<double>((static_cast<qmc::u128>(high_) << 64) | low_); }

}  // namespace qmcrad::solver
