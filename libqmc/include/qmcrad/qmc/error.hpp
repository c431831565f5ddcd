#pragma once
// The one error type of libqmc. Library code never prints and never exits: a bad
// argument (unknown sequence name, a dimension past a sequence's limit, an index past a
// generator's period) throws QmcError with a message that names the value and the limit.

#include <stdexcept>
#include <string>

namespace qmcrad::qmc {

class QmcError : public std::invalid_argument {
 public:
  explicit QmcError(const std::string& what) : std::invalid_argument(what) {}
};

}  // namespace qmcrad::qmc
