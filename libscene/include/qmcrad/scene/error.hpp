#pragma once
// Errors and warnings of libscene. Library code never prints: an unusable input throws
// SceneError, whose message reads "file:line: what" (the line where there is one); a usable
// input with problems returns Diagnostics (warnings) for the tool to list.

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace qmcrad::scene {

/// Where in which file (line 0: the file as a whole).
struct Location {
  std::string file;
  std::size_t line = 0;
  std::string str() const { return line ? file + ":" + std::to_string(line) : file; }
};

class SceneError : public std::runtime_error {
 public:
  enum class Kind {
    Unreadable,  ///< missing, unreadable, not text where text is needed, truncated
    Invalid,     ///< readable, but its contents are wrong (an index out of range, NaN)
  };
  SceneError(Kind kind, Location where, const std::string& what)
      : std::runtime_error(where.str() + ": " + what), kind_(kind), where_(std::move(where)) {}
  Kind kind() const { return kind_; }
  const Location& where() const { return where_; }

 private:
  Kind kind_;
  Location where_;
};

struct Diagnostic {
  Location where;
  std::string message;
  std::string str() const { return where.str() + ": " + message; }
};
using Diagnostics = std::vector<Diagnostic>;

}  // namespace qmcrad::scene
