#pragma once
// The solution file: a versioned binary file with a checksum, written atomically; a file
// that is corrupt, of another version, or of another scene is refused with a SolutionError.

#include <string>

#include "qmcrad/solver/solution.hpp"

namespace qmcrad::solver {

/// Format 3 for a per-triangle solution; format 4 adds the element table of an element mesh.
void write_solution(const Solution& solution, const std::string& path);
/// Reads and checks a solution file (format 3 or 4; an element table must partition every
/// triangle).
Solution read_solution(const std::string& path);
}  // namespace qmcrad::solver
